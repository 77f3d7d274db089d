// uv_mapping at the start of a texture (plain and patterned) and of a normal: the rest of
// the block is evaluated at the hit's (u, v, 0); object transforms leave it alone.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0.5,-5> look_at <0,0.2,0> }
light_source { <3,5,-4> rgb 1 }
sphere { 0, 0.8 texture { uv_mapping pigment { checker rgb 1 rgb <0.2,0.3,0.9> scale 0.1 } } translate <-1.8,0.8,0> }
sphere { 0, 0.8 texture { uv_mapping checker texture { pigment { rgb 1 } } texture { pigment { rgb <1,0,0> } finish { phong 1 } } scale 0.1 } translate <0,0.8,0> }
torus { 0.6, 0.25 texture { uv_mapping pigment { checker rgb 1 rgb 0 scale 0.1 } normal { bumps 0.5 scale 0.05 } finish { phong 1 } } rotate x*-60 scale 1.2 translate <1.8,0.8,0> }
box { -0.6, 0.6 pigment { rgb <0.9,0.8,0.3> } normal { uv_mapping gradient x 0.8 scale 0.1 } rotate <20,30,0> translate <0,-0.9,-0.5> }
