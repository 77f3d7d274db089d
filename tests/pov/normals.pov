// Normals: bumps, dents, ripples, waves, wrinkles, quilted and slope normals (granite with
// slope_map, gradient, crackle), bump_size, normal_map, no_bump_scale, object transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 52 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <7, 4, -6> rgb 0.5 }
background { rgb <0.15, 0.2, 0.3> }
#declare F = finish { phong 0.6 phong_size 30 specular 0.3 }
plane { y, 0 pigment { rgb <0.7, 0.7, 0.65> } normal { ripples 0.6 frequency 3 } finish { F } }
#declare Row1 = 2.2;
sphere { <-3, 1, Row1>, 1 pigment { rgb <0.9, 0.3, 0.2> } normal { bumps 0.8 scale 0.2 } finish { F } }
sphere { <-1, 1, Row1>, 1 pigment { rgb <0.3, 0.9, 0.3> } normal { dents 2 scale 0.3 } finish { F } }
sphere { < 1, 1, Row1>, 1 pigment { rgb <0.3, 0.4, 0.9> } normal { waves 0.7 frequency 4 } finish { F } }
sphere { < 3, 1, Row1>, 1 pigment { rgb <0.9, 0.9, 0.3> } normal { wrinkles 0.9 scale 0.4 } finish { F } }
sphere { <-3, 0.8, 0>, 0.8 pigment { rgb 0.8 } normal { granite 0.6 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.5 } finish { F } }
sphere { <-1, 0.8, 0>, 0.8 pigment { rgb <0.8, 0.5, 0.9> } normal { gradient x 2 triangle_wave scale 0.25 } finish { F } }
sphere { < 1, 0.8, 0>, 0.8 pigment { rgb <0.5, 0.8, 0.8> } normal { crackle bump_size 1.5 scale 0.3 accuracy 0.01 } finish { F } }
sphere { < 3, 0.8, 0>, 0.8 pigment { rgb <0.9, 0.6, 0.4> } normal { gradient y normal_map { [0 bumps 1 scale 0.1] [1 quilted 1 control0 0.5 control1 0.7 scale 0.25] } translate -y * 0.5 scale 1.6 } finish { F } }
box { <-3.8, 0, -2.2>, <-2.2, 0.5, -1.2> pigment { rgb 0.7 } normal { bumps 1 scale 0.1 no_bump_scale } scale <1, 1, 1> finish { F } }
box { <-1.8, 0, -2.2>, <-0.2, 0.5, -1.2> pigment { rgb 0.7 } normal { leopard 2 scale 0.05 } finish { F } }
box { < 0.2, 0, -2.2>, < 1.8, 0.5, -1.2> pigment { rgb 0.7 } normal { average normal_map { [1 ripples 1 scale 0.3] [1 bumps 1 scale 0.1] } } finish { F } }
box { < 2.2, 0, -2.2>, < 3.8, 0.5, -1.2> pigment { rgb 0.7 } normal { checker normal { bumps 1 scale 0.05 } normal { dents 2 scale 0.2 } scale 0.4 } finish { F } }
