// Normals: bumps, dents, ripples, waves, wrinkles with amounts and bump_size, pattern
// normals with slope_map and normal_map, a checker normal list, declared normals and a
// normal inside a texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 52 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <6, 6, -4> rgb 0.4 shadowless }
background { rgb <0.15, 0.2, 0.3> }
#declare N = normal { dents 0.8 scale 0.3 }
#declare F = finish { phong 0.6 phong_size 30 }
plane { y, 0 pigment { rgb 0.7 } normal { ripples 0.5 scale 0.8 translate <1, 0, 2> } finish { F } }
sphere { <-3, 1, 2.2>, 1 pigment { rgb <0.8, 0.3, 0.2> } normal { bumps 0.6 scale 0.2 } finish { F } }
sphere { <-1, 1, 2.2>, 1 pigment { rgb <0.2, 0.6, 0.3> } normal { N } finish { F } }
sphere { < 1, 1, 2.2>, 1 texture { pigment { rgb <0.3, 0.4, 0.9> } normal { waves 0.7 frequency 2 scale 0.5 } finish { F } } }
sphere { < 3, 1, 2.2>, 1 pigment { rgb 0.9 } normal { wrinkles bump_size 0.8 scale 0.3 } finish { F } }
sphere { <-3, 0.8, 0>, 0.8 pigment { rgb <0.9, 0.8, 0.3> } normal { gradient y, 1 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.3 } finish { F } }
sphere { <-1, 0.8, 0>, 0.8 pigment { rgb <0.6, 0.6, 0.9> } normal { bozo normal_map { [0.3 N] [0.7 bumps 0.5 scale 0.1] } scale 0.5 } finish { F } }
sphere { < 1, 0.8, 0>, 0.8 pigment { rgb <0.9, 0.5, 0.7> } normal { checker normal { bumps 0.8 scale 0.1 } normal { dents 0.5 scale 0.1 } scale 0.4 } finish { F } }
sphere { < 3, 0.8, 0>, 0.8 pigment { rgb <0.5, 0.9, 0.9> } normal { marble 0.6 turbulence 0.4 scale 0.5 } finish { F } }
box { <-3.8, 0, -2.2>, <-2.2, 0.5, -1.2> pigment { rgb 0.8 } normal { crackle 0.7 scale 0.2 } finish { F } }
box { <-1.8, 0, -2.2>, <-0.2, 0.5, -1.2> pigment { rgb 0.8 } normal { granite 0.4 scale 0.5 } finish { F } }
box { < 0.2, 0, -2.2>, < 1.8, 0.5, -1.2> pigment { rgb 0.8 } normal { leopard 0.9 scale 0.1 } finish { F } }
box { < 2.2, 0, -2.2>, < 3.8, 0.5, -1.2> pigment { rgb 0.8 } normal { onion 0.5 scale 0.3 } finish { F } }
