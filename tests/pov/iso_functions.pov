// isosurfaces of functions.inc's internal functions: f_torus, f_rounded_box,
// f_superellipsoid, f_helix1, a sphere displaced by f_noise3d, and a pattern function
// (bozo) and a declared user function built on them
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0, 5, -10> look_at <0, 0.2, 0> angle 58 }
light_source { <-10, 14, -12> color rgb 1 }
light_source { <10, 5, -6> color rgb 0.3 shadowless }
background { color rgb <0.3, 0.35, 0.5> }
plane { y, -1.2 pigment { color rgb <0.75, 0.72, 0.65> } }
isosurface {
  function { f_torus(x, y, z, 0.9, 0.3) }
  contained_by { box { <-1.25, -0.35, -1.25>, <1.25, 0.35, 1.25> } }
  max_gradient 1.1
  pigment { color rgb <1, 0.5, 0.2> }
  finish { phong 0.5 }
  rotate -25*x translate <-3.4, 0, 2>
}
isosurface {
  function { f_rounded_box(x, y, z, 0.25, 1, 0.8, 0.9) }
  contained_by { box { <-1.05, -0.85, -0.95>, <1.05, 0.85, 0.95> } }
  max_gradient 1.2
  pigment { color rgb <0.3, 0.55, 1> }
  rotate 30*y translate <0, -0.35, 2.2>
}
isosurface {
  function { f_superellipsoid(x, y, z, 0.3, 0.6) }
  contained_by { box { -1.05, 1.05 } }
  max_gradient 3
  pigment { color rgb <0.9, 0.85, 0.3> }
  scale 0.9 rotate <-20, 40, 0> translate <3.4, 0, 2>
}
// a sphere displaced by noise
isosurface {
  function { f_sphere(x, y, z, 0.9) - f_noise3d(x*3, y*3, z*3)*0.45 }
  contained_by { sphere { 0, 1.15 } }
  max_gradient 2.6
  pigment { color rgb <0.4, 0.85, 0.45> }
  translate <-2.2, 0, -1.6>
}
// a pattern function and a user function of internals
#declare F_Bozo = function { pattern { bozo scale 0.4 } }
#declare F_Blobby = function(x, y, z, R) { f_sphere(x, y, z, R) + F_Bozo(x, y, z)*0.5 - 0.25 }
isosurface {
  function { F_Blobby(x, y, z, 0.85) }
  contained_by { box { -1.1, 1.1 } }
  max_gradient 3.5
  pigment { color rgb <0.85, 0.4, 0.8> }
  translate <0.6, 0, -1.8>
}
isosurface {
  function { f_helix1(x, y, z, 2, 5, 0.12, 0.5, 1, 1, 0) }
  contained_by { box { <-0.8, -1.1, -0.8>, <0.8, 1.1, 0.8> } }
  max_gradient 3.5
  pigment { color rgb <0.95, 0.95, 0.95> }
  translate <3.3, 0, -1.6>
}
