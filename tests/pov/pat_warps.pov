// Warps in POV-Ray's order: repeat, black_hole, cylindrical/spherical/toroidal/planar mappings, turbulence before and after a scale.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at 0 angle 60 }
light_source { <-5, 8, -10> rgb 1 }
#declare M = color_map { [0 rgb <0.1, 0.1, 0.4>] [0.5 rgb <0.9, 0.9, 0.6>] [1 rgb <0.5, 0.1, 0.1>] }
plane { -z, -1 pigment { gradient x color_map { M } warp { repeat x * 0.7 flip x offset <0, 0.3, 0> } warp { black_hole <0.5, 0.5, 0>, 1.2 strength 0.8 falloff 2 inverse } scale 1.5 } finish { ambient 0.25 } }
sphere { <-2.2, 1, 0>, 0.9 pigment { gradient y color_map { M } warp { cylindrical orientation y dist_exp 1 } scale 0.3 } }
sphere { < 0, 1, 0>, 0.9 pigment { checker rgb 1 rgb <0.2, 0.4, 0.2> warp { spherical orientation y } scale <0.1, 0.2, 1> } }
sphere { < 2.2, 1, 0>, 0.9 pigment { gradient x color_map { M } warp { toroidal major_radius 1 } frequency 3 } }
sphere { <-2.2, -1.1, 0>, 0.9 pigment { leopard color_map { M } scale 0.3 warp { turbulence 0.4 } rotate 40 * z warp { repeat z } translate 0.2 } }
sphere { < 0, -1.1, 0>, 0.9 pigment { bozo color_map { M } scale 0.5 warp { turbulence 0.5 } } }
sphere { < 2.2, -1.1, 0>, 0.9 pigment { bozo color_map { M } warp { turbulence 0.5 } scale 0.5 } }
