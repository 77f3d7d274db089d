// Shadows through layered and patterned textures with filter and transmit (POV-Ray's
// ComputeShadowColour: each layer's rgb*filter + transmit).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -5> look_at <0, 0, 0> angle 55 }
light_source { <2, 8, -3> rgb 1 }
plane { y, 0 pigment { rgb 0.9 } }
box { <-2, 1, -1>, <-0.2, 1.1, 1> texture { pigment { rgbf <1, 0.2, 0.2, 0.7> } } texture { pigment { rgbt <0.2, 1, 0.2, 0.5> } } }
box { <0.2, 1, -1>, <2, 1.1, 1> texture { pigment { checker rgbf <1, 0.2, 0.2, 0.9> rgbt <0, 0, 1, 0.4> scale 0.3 } } texture { pigment { rgbft <0.5, 0.5, 1, 0.3, 0.4> } } }
