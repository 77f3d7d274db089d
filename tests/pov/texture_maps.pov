// Patterned textures: texture_map, checker texture lists, average textures and layered
// textures with transparent upper layers, reflection and a shadow through a patterned texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 52 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <6, 6, -4> rgb 0.4 }
background { rgb <0.15, 0.2, 0.3> }
#declare T1 = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.8 } }
#declare T2 = texture { pigment { rgb <0.1, 0.3, 0.9> } finish { reflection 0.3 } }
#declare T3 = texture { pigment { rgbt <0.2, 0.9, 0.2, 0.6> } }
plane { y, 0 texture { checker texture { pigment { rgb 0.8 } } texture { pigment { rgb 0.4 } finish { diffuse 0.9 } } } }
sphere { <-3, 1, 1>, 1 texture { gradient y texture_map { [0 T1] [0.5 T2] [1 T3] } scale 2 translate -y } }
sphere { <-1, 1, 1>, 1 texture { bozo texture_map { [0.3 T1] [0.7 T2] } scale 0.4 } }
sphere { < 1, 1, 1>, 1 texture { average texture_map { [1 T1] [1 T2] [2 T3] } } }
sphere { < 3, 1, 1>, 1 texture { pigment { rgb <1, 0.9, 0.6> } } texture { pigment { checker rgbt <0, 0, 0, 1> rgbf <0, 0, 1, 0.5> scale 0.3 } } }
box { <-2, 0.01, -2.5>, <2, 1.2, -2.2> texture { marble texture_map { [0 pigment { rgbt <1, 1, 1, 0.8> }] [1 pigment { rgb <0.5, 0.2, 0.1> }] } scale 0.6 turbulence 0.5 } }
