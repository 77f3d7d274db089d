// Cellular and fractal patterns: cells, crackle forms/metrics/offset/solid, mandel and julia with exponents, spirals, ripples, waves, quilted.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -7> look_at 0 angle 60 }
light_source { <-5, 8, -10> rgb 1 }
#declare M = color_map { [0 rgb <0.05, 0.05, 0.2>] [0.3 rgb <0.2, 0.6, 0.9>] [0.7 rgb <1, 0.9, 0.4>] [1 rgb <0.6, 0.05, 0.05>] }
#declare S = 0.75;
plane { -z, -1 pigment { mandel 40 exponent 3 color_map { M } scale 2.5 translate <0, 0, 0> } finish { ambient 0.3 } }
sphere { <-3, 1.6, 0>, S pigment { cells color_map { M } scale 0.3 } }
sphere { <-1, 1.6, 0>, S pigment { crackle color_map { M } scale 0.3 } }
sphere { < 1, 1.6, 0>, S pigment { crackle form <1, 0, 0> metric 1 color_map { M } scale 0.3 } }
sphere { < 3, 1.6, 0>, S pigment { crackle metric 3 offset 0.2 form <-0.5, 0.7, 0.2> color_map { M } scale 0.3 } }
sphere { <-3, 0, 0>, S pigment { crackle solid color_map { M } scale 0.3 } }
sphere { <-1, 0, 0>, S pigment { julia <0.353, 0.288>, 30 color_map { M } scale 0.7 } }
sphere { < 1, 0, 0>, S pigment { julia <-0.4, 0.6>, 20 exponent 5 interior 1, 2 color_map { M } scale 0.7 } }
sphere { < 3, 0, 0>, S pigment { spiral2 4 color_map { M } scale 0.3 } }
sphere { <-3, -1.6, 0>, S pigment { ripples color_map { M } frequency 4 } }
sphere { <-1, -1.6, 0>, S pigment { waves color_map { M } frequency 3 } }
sphere { < 1, -1.6, 0>, S pigment { quilted control0 0.3 control1 0.8 color_map { M } scale 0.25 } }
sphere { < 3, -1.6, 0>, S pigment { hexagon rgb 1 rgb <0.8, 0.4, 0> rgb <0.1, 0.1, 0.1> scale 0.15 } }
