// polygon and prism: sub-polygons, a non-planar polygon (ignored), every spline type, both sweeps, open, sturm
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 9, -11> look_at <0, 0.5, 0> angle 50 }
light_source { <-20, 30, -25> color rgb 1 }
light_source { <25, 10, -5> color rgb 0.4 }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
// a square with a square hole and a triangle: three sub-polygons
polygon { 13,
  <0,0>, <2,0>, <2,2>, <0,2>, <0,0>,
  <0.5,0.5>, <1.5,0.5>, <1.5,1.5>, <0.5,1.5>, <0.5,0.5>,
  <2.5,0>, <3.5,0>, <3,1>
  pigment { color rgb <1, 0.3, 0.2> } rotate <-60, 20, 0> translate <-5, 0.5, 3> }
// a non-planar polygon: ignored
polygon { 4, <0,0,0>, <1,0,0>, <1,1,1>, <0,1,0> pigment { color rgb 1 } translate <3,1,3> }
prism { linear_sweep linear_spline 0, 1, 7,
  <0,0>, <1,0>, <1.5,0.8>, <0.5,1.5>, <-0.5,0.8>, <0,0>, <0,0>
  pigment { color rgb <0.2, 0.8, 0.3> } translate <-4, 0, -2> }
prism { quadratic_spline 0, 1.2, 6,
  <1,0>, <1,1>, <-1,1>, <-1,-1>, <1,-1>, <1,1>
  pigment { color rgb <0.2, 0.4, 1> } translate <-1, 0, -2> }
prism { cubic_spline 0, 0.8, 8,
  <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1>, <1,0>, <0,1>, <-1,0>
  sturm pigment { color rgb <1, 0.8, 0.1> } translate <1.5, 0, -2> }
prism { bezier_spline 0, 1, 8,
  <-1,0>, <-1,1>, <1,1>, <1,0>, <1,0>, <1,-1>, <-1,-1>, <-1,0>
  pigment { color rgb <0.9, 0.3, 0.9> } translate <4, 0, -2> }
prism { conic_sweep linear_spline 0, 1, 5,
  <1,1>, <-1,1>, <-1,-1>, <1,-1>, <1,1>
  rotate 180*x translate y pigment { color rgb <0.3, 0.9, 0.9> } scale <1,1.5,1> translate <-2, 0, 2> }
prism { conic_sweep cubic_spline 0.3, 1, 8,
  <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1>, <1,0>, <0,1>, <-1,0>
  rotate 180*x translate y pigment { color rgb <1, 0.5, 0.2> } scale 1.5 translate <1, 0, 2> }
prism { linear_spline -0.5, 0.5, 5, <0,0>, <1.2,0>, <1.2,1.2>, <0,1.2>, <0,0> open
  pigment { color rgb <0.9, 0.9, 0.9> } rotate 30*y translate <3.5, 0.5, 2> }
