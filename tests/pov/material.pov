// material {}: a declared material, transforms inside material moving the object's own texture, a second material layered on top
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.5, 0> angle 50 }
light_source { <-20, 30, -25> color rgb 1 }
plane { y, -1 pigment { color rgb 0.8 } }
#declare M = material { texture { pigment { checker color rgb <1,0,0> color rgb 1 scale 0.5 } } interior { ior 1.5 } }
sphere { 0, 1 material { M translate 0.25*x } translate <-2.5,0,0> }
sphere { 0, 1 pigment { checker color rgb <0,0,1> color rgb 1 scale 0.5 } material { translate 0.25*y } }
sphere { 0, 1 material { M } material { texture { pigment { color rgbt <0,1,0,0.5> } } } translate <2.5,0,0> }
