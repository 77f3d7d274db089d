// lathe: every spline type (linear, quadratic, cubic, bezier), sturm, a transformed lathe, CSG with a lathe
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -11> look_at <0, 1, 0> angle 50 }
light_source { <-20, 30, -25> color rgb 1 }
light_source { <25, 10, -5> color rgb 0.4 }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
// a vase profile, closed back to the axis
lathe { linear_spline 8,
  <0,0>, <1,0>, <1.2,0.5>, <0.6,1.2>, <0.5,1.8>, <0.9,2.4>, <0.8,2.5>, <0,2.5>
  pigment { color rgb <1, 0.3, 0.2> } translate <-4.5, 0, 0> }
lathe { quadratic_spline 7,
  <0,-0.5>, <0,0>, <1,0.3>, <0.4,1.2>, <0.9,2>, <0,2.6>, <0,3>
  pigment { color rgb <0.2, 0.8, 0.3> } translate <-1.5, 0, 0> }
lathe { cubic_spline 8,
  <0,-0.5>, <0,0>, <1.1,0.2>, <0.5,1>, <0.8,1.8>, <0.3,2.4>, <0,2.6>, <0,3>
  sturm pigment { color rgb <0.2, 0.4, 1> } translate <1.5, 0, 0> }
lathe { bezier_spline 8,
  <0,0>, <1.5,0>, <1.5,1>, <0.6,1.3>, <0.6,1.3>, <0.2,1.6>, <1.2,2.5>, <0,2.6>
  pigment { color rgb <0.9, 0.3, 0.9> } translate <4.5, 0, 0> }
// a torus-like ring lathe, tilted
lathe { linear_spline 5, <1,0>, <1.4,0>, <1.4,0.4>, <1,0.4>, <1,0>
  pigment { color rgb <1, 0.8, 0.1> } rotate <-30, 0, 20> scale 0.8 translate <-2.5, 0.8, -3> }
// difference: a cubic lathe cut by a box
difference {
  lathe { cubic_spline 6, <0,-0.3>, <0.8,0>, <1,0.6>, <0.6,1.2>, <0,1.5>, <-0.2,1.8> }
  box { <0,-1,-2>, <2,2,0> }
  pigment { color rgb <0.3, 0.9, 0.9> } translate <2.5, 0, -3> }
