// open isosurfaces (no container faces: cut solids show their inside), all_intersections
// and max_trace in CSG and through transparent surfaces, a ray-starts-inside container
// (the camera in a huge isosurface's sphere container), evaluate
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.2, 0> angle 60 }
light_source { <-5, 8, -5> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.3 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, -1.2 pigment { checker color rgb 0.8 color rgb 0.4 } }
// a sphere cut open by its box: through the holes its inside shows
isosurface {
  function { x*x + y*y + z*z - 1.4 }
  contained_by { box { -1, 1 } }
  open
  max_gradient 3.5
  pigment { color rgb <1, 0.6, 0.25> }
  rotate <-20, 30, 0> translate <-3.4, 0, 1.5>
}
// a sine sheet, open: a surface without a solid, seen from both sides
isosurface {
  function { y - 0.3*sin(3*x)*sin(2*z) }
  contained_by { sphere { 0, 1.1 } }
  open
  max_gradient 1.8
  pigment { color rgb <0.35, 0.8, 0.45> }
  rotate -30*x translate <0, 0, 1.5>
}
// CSG needs every crossing: first the default (max_trace 1), then all_intersections
#declare f_rings = function { pow(sqrt(x*x + z*z) - 0.7, 2) + y*y - 0.08 }
intersection {
  isosurface { function { f_rings(x, y, z) } contained_by { box { -1.1, 1.1 } } max_gradient 2 }
  box { <-2, -2, -2>, <2, 2, 0.3> }
  pigment { color rgb <0.4, 0.6, 1> }
  rotate -60*x translate <3.3, 0, 1.5>
}
intersection {
  isosurface { function { f_rings(x, y, z) } contained_by { box { -1.1, 1.1 } } max_gradient 2
    all_intersections }
  box { <-2, -2, -2>, <2, 2, 0.3> }
  pigment { color rgb <0.4, 0.6, 1> }
  rotate -60*x translate <3.3, 0, -2>
}
// transparent: the ray leaves every surface and searches again from inside the container
isosurface {
  function { abs(x) + abs(y) + abs(z) - 0.9 + 0.2*sin(6*y) }
  contained_by { box { -1.1, 1.1 } }
  max_trace 3
  max_gradient 3.5
  pigment { color rgbt <1, 0.4, 0.5, 0.6> }
  translate <-3, 0, -2>
}
// evaluate: max_gradient adapts as POV-Ray's does
isosurface {
  function { sqrt(x*x + y*y + z*z) - 0.8 + 0.08*sin(12*x) }
  contained_by { sphere { 0, 1 } }
  evaluate 2, 1.2, 0.95
  pigment { color rgb <0.9, 0.9, 0.5> }
  translate <0, 0, -2>
}
// a round wall around the scene, open: camera rays start inside its sphere container and
// inside its solid, so the search takes the sign it starts with as "outside"
isosurface {
  function { sqrt(x*x + z*z) - 10 + 0.3*sin(2*y) }
  contained_by { sphere { 0, 14 } }
  open
  max_gradient 1.1
  pigment { color rgb <0.7, 0.7, 0.75> }
}
