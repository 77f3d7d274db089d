// uv_mapping on the objects that have POV-Ray uv coordinates: sphere, box (world-frame and
// rotated), torus, ovus, lathe and sor (curve and caps).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,2,-6> look_at <0,0.3,0> }
light_source { <3,5,-4> rgb 1 }
#declare P = pigment { uv_mapping checker rgb <1,0.2,0.1> rgb <0.1,0.3,1> scale <0.125,0.1,1> }
sphere { 0, 0.8 pigment { P } translate <-2,0.8,0> }
box { -0.6, 0.6 pigment { P } rotate <20,30,0> translate <0,0.6,0> }
torus { 0.6, 0.25 pigment { P } rotate x*-60 translate <2,0.7,0> }
ovus { 0.6, 0.4 pigment { P } translate <-1,0,-2> }
lathe { linear_spline 4, <0,0>, <0.5,0.2>, <0.3,0.8>, <0,1> pigment { P } translate <1,0,-2> }
sor { 5, <0,0>, <0.5,0>, <0.3,0.5>, <0.4,1>, <0.2,1.2> pigment { P } translate <-2.2,0,-2.5> }
box { <-1,0,-1>, <1,0.3,2> pigment { P } scale <0.5,1,0.5> translate <1.2,0,-3.2> }
