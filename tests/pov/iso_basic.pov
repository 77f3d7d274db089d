// isosurfaces of user functions in both containers: a sphere and a cube cut by their box
// (closed: the container's faces show where the function is negative on them), a bumpy
// sphere in a sphere container, threshold, a transformed and a declared copy, CSG and
// clipped_by
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.3, 0> angle 62 }
light_source { <-8, 12, -10> color rgb 1 }
light_source { <9, 6, -4> color rgb 0.35 }
background { color rgb <0.25, 0.35, 0.55> }
plane { y, -1.2 pigment { checker color rgb 0.85 color rgb 0.35 scale 1.5 } }
// a sphere function whose solid is cut by the box container: flat faces where it is cut
isosurface {
  function { x*x + y*y + z*z - 1.3 }
  contained_by { box { -1, 1 } }
  max_gradient 3.5
  pigment { color rgb <1, 0.55, 0.2> }
  finish { phong 0.4 }
  translate <-3.3, 0, 1.5>
}
// a bumpy sphere in a sphere container
isosurface {
  function { sqrt(x*x + y*y + z*z) - 0.9 + 0.12*sin(9*x)*sin(9*y)*sin(9*z) }
  contained_by { sphere { 0, 1.15 } }
  max_gradient 2.2
  accuracy 0.0005
  pigment { color rgb <0.3, 0.85, 0.4> }
  translate <0, 0, 1.5>
}
// a rounded cube from a superquadric, with threshold, rotated and scaled
isosurface {
  function { pow(abs(x), 4) + pow(abs(y), 4) + pow(abs(z), 4) }
  threshold 0.6
  contained_by { box { -1.1, 1.1 } }
  max_gradient 4.5
  pigment { color rgb <0.35, 0.5, 1> }
  finish { specular 0.4 }
  scale 0.9 rotate <20, 35, 0> translate <3.3, 0, 1.5>
}
// a plane-like surface (a sine sheet) in a box, and a declared isosurface used twice
#declare Sheet = isosurface {
  function { y - 0.25*sin(4*x)*cos(3*z) }
  contained_by { box { <-1, -0.4, -1>, <1, 0.4, 1> } }
  max_gradient 1.8
  pigment { color rgb <0.9, 0.85, 0.3> }
}
object { Sheet translate <-2, -0.4, -2.2> }
object { Sheet rotate 90*x scale 0.7 translate <0.3, 0, -2.4> }
// CSG: an isosurface minus a sphere, and a clipped one
difference {
  isosurface { function { abs(x) + abs(y) + abs(z) - 1 } contained_by { box { -1, 1 } } max_gradient 1.8 }
  sphere { <0, 0.5, -0.5>, 0.6 }
  pigment { color rgb <0.9, 0.3, 0.6> }
  translate <2.6, 0, -2.2>
}
isosurface {
  function { x*x + z*z - 0.3 + 0*y }
  contained_by { box { <-1, -1, -1>, <1, 1.5, 1> } }
  max_gradient 2.5
  clipped_by { plane { z, 0.2 } }
  pigment { color rgb <0.6, 0.9, 0.9> }
  scale 0.8 translate <4.8, -0.2, -1>
}
