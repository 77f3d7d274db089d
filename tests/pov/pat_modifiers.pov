// Pattern modifiers in POV-Ray's order rules: transforms and warps in sequence (repeat,
// black_hole, turbulence, cylindrical, spherical, planar), classic turbulence with octaves,
// omega and lambda, frequency, phase, the wave types and noise_generator.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 52 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <6, 6, -4> rgb 0.4 shadowless }
background { rgb <0.15, 0.2, 0.3> }
#declare M = color_map { [0 rgb <0.9, 0.8, 0.2>] [0.5 rgb <0.1, 0.3, 0.6>] [1 rgb <0.9, 0.9, 0.9>] }
plane { y, 0 pigment { gradient x color_map { M } warp { repeat 2*x flip x } warp { black_hole <0, 0, 2>, 1.5 strength 1.2 } scale 0.7 } }
sphere { <-3, 1, 2.2>, 1 pigment { bozo color_map { M } scale 0.3 warp { turbulence 0.5 octaves 3 omega 0.6 lambda 2.5 } rotate 30*z } }
sphere { <-1, 1, 2.2>, 1 pigment { gradient y frequency 3 phase 0.2 sine_wave color_map { M } } }
sphere { < 1, 1, 2.2>, 1 pigment { onion scallop_wave color_map { M } scale 0.4 turbulence 0.3 noise_generator 1 } }
sphere { < 3, 1, 2.2>, 1 pigment { granite poly_wave 2.5 color_map { M } noise_generator 3 } }
sphere { <-3, 0.8, 0>, 0.8 pigment { checker color rgb 1 color rgb <0.8, 0.1, 0.1> scale 0.2 warp { cylindrical orientation y dist_exp 1 } } }
sphere { <-1, 0.8, 0>, 0.8 pigment { hexagon color rgb 1 color rgb 0.5 color rgb <0, 0.3, 0> scale 0.15 warp { spherical } } }
sphere { < 1, 0.8, 0>, 0.8 pigment { wood cubic_wave color_map { M } turbulence 0.1 octaves 2 scale 0.2 } }
sphere { < 3, 0.8, 0>, 0.8 pigment { leopard triangle_wave color_map { M } scale 0.1 warp { planar y, 0.3 } } }
box { <-3.8, 0, -2.2>, <-2.2, 0.5, -1.2> pigment { crackle form <1, 0, 0> metric 1 color_map { M } scale 0.3 } }
box { <-1.8, 0, -2.2>, <-0.2, 0.5, -1.2> pigment { cells color_map { M } scale 0.2 translate 0.1 rotate 20*y } }
box { < 0.2, 0, -2.2>, < 1.8, 0.5, -1.2> pigment { brick color rgb 0.9 color rgb <0.6, 0.2, 0.1> brick_size <0.5, 0.2, 0.3> mortar 0.03 } }
box { < 2.2, 0, -2.2>, < 3.8, 0.5, -1.2> pigment { spiral2 3 color_map { M } scale 0.3 rotate 90*x } }
