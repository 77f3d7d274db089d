// object pattern: inside/outside of an object
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 10, -10> color rgb 1 }
box { <-2, -0.5, -0.5>, <2, 2, 0.5>
  pigment { object { sphere { <0, 0.7, 0>, 1.2 } color rgb <1,0.3,0.1> color rgb <0.1,0.3,1> } }
}
plane { y, -0.5 pigment { object { cylinder { <0,-1,0>, <0,1,0>, 1 } pigment { checker rgb 1 rgb 0.5 scale 0.3 } pigment { rgb <0.2,0.6,0.2> } } } }
