// Pattern-heavy: granite over the whole frame, all three noise generators (bench scene).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 angle 60 }
light_source { <-5, 8, -10> rgb 1 }
#declare M = color_map { [0 rgb <0.95, 0.9, 0.85>] [0.3 rgb <0.6, 0.45, 0.4>] [0.6 rgb <0.3, 0.3, 0.35>] [1 rgb 0.05] }
plane { -z, -1 pigment { granite color_map { M } scale 0.8 } finish { ambient 0.2 diffuse 0.8 } }
sphere { <-2, 0, 0>, 0.9 pigment { granite noise_generator 1 color_map { M } scale 0.5 } }
sphere { < 0, 0, 0>, 0.9 pigment { granite noise_generator 2 color_map { M } scale 0.5 } }
sphere { < 2, 0, 0>, 0.9 pigment { granite noise_generator 3 color_map { M } scale 0.5 } }
