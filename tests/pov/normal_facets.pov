// facets normal
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 10, -10> color rgb 1 }
sphere { <-1.1, 1, 0>, 1 pigment { rgb <1,0.8,0.3> } normal { facets size 0.2 } finish { phong 0.8 } }
sphere { <1.1, 1, 0>, 1 pigment { rgb <0.4,0.7,1> } normal { facets coords 0.4 scale 0.3 } finish { phong 0.8 } }
plane { y, 0 pigment { rgb 0.7 } normal { facets coords 0.8 size 0.5 metric 1 } }
