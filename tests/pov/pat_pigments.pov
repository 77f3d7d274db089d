// Patterned pigments: color_map, pigment_map, block lists, average and the default maps.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 52 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <6, 6, -4> rgb 0.4 shadowless }
background { rgb <0.15, 0.2, 0.3> }
plane { y, 0 pigment { hexagon rgb <0.8, 0.8, 0.7> rgb <0.5, 0.5, 0.45> rgb <0.3, 0.3, 0.3> scale 0.6 } }
#declare Row1 = 2.2;
sphere { <-3, 1, Row1>, 1 pigment { bozo scale 0.5 } }
sphere { <-1, 1, Row1>, 1 pigment { wood scale 0.3 rotate <30, 60, 0> } }
sphere { < 1, 1, Row1>, 1 pigment { agate scale 0.8 } }
sphere { < 3, 1, Row1>, 1 pigment { radial frequency 6 } }
sphere { <-3, 0.8, 0>, 0.8 pigment { marble turbulence 0.8 octaves 4 color_map { [0 rgb 1] [0.7 rgb <0.3, 0.2, 0.5>] [1 rgb 0] } scale 0.8 } }
sphere { <-1, 0.8, 0>, 0.8 pigment { gradient y pigment_map { [0 checker rgb 1 rgb <0, 0.4, 0> scale 0.2] [0.5 spotted] [1 onion color_map { [0 rgb <1, 0.5, 0>] [1 rgb <0, 0, 1>] } scale 0.3] } translate -y * 0.5 scale 1.6 } }
sphere { < 1, 0.8, 0>, 0.8 pigment { average pigment_map { [1 gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 1, 0>] }] [2 leopard scale 0.1] [1 rgb <0, 0, 1>] } } }
sphere { < 3, 0.8, 0>, 0.8 pigment { brick scale 0.08 } }
box { <-3.8, 0, -2.2>, <-2.2, 0.5, -1.2> pigment { granite color_map { [0 rgb <0.9, 0.9, 0.9>] [0.4 rgb <0.4, 0.3, 0.3>] [1 rgb 0] } scale 0.5 } }
box { <-1.8, 0, -2.2>, <-0.2, 0.5, -1.2> pigment { crackle color_map { [0 rgb <1, 1, 0.6>] [0.05 rgb <0.8, 0.6, 0.2>] [1 rgb <0.3, 0.2, 0>] } scale 0.25 } }
box { < 0.2, 0, -2.2>, < 1.8, 0.5, -1.2> pigment { wrinkles turbulence 0.3 sine_wave color_map { [0 rgb <0, 0.2, 0.5>] [1 rgb <0.9, 1, 1>] } scale 0.3 } }
box { < 2.2, 0, -2.2>, < 3.8, 0.5, -1.2> pigment { checker pigment { spiral1 5 } pigment { rgbt <1, 0.5, 0.2, 0.5> } scale 0.4 } }
