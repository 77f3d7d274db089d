// Pattern-heavy: wood and marble with turbulence, triangle waves and their default maps (bench scene).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 angle 60 }
light_source { <-5, 8, -10> rgb 1 }
plane { -z, -1 pigment { wood turbulence 0.08 octaves 4 color_map { [0 rgb <0.85, 0.6, 0.35>] [0.6 rgb <0.6, 0.35, 0.15>] [1 rgb <0.35, 0.18, 0.06>] } scale 0.4 rotate <5, 70, 0> } finish { ambient 0.2 } }
sphere { <-2, 0, 0>, 0.9 pigment { wood scale 0.2 rotate <30, 20, 0> } }
sphere { < 0, 0, 0>, 0.9 pigment { wood turbulence <0.1, 0.3, 0> noise_generator 3 ramp_wave color_map { [0 rgb <1, 0.9, 0.7>] [1 rgb <0.4, 0.2, 0.1>] } scale 0.15 } }
sphere { < 2, 0, 0>, 0.9 pigment { marble turbulence 0.9 color_map { [0 rgb 1] [0.8 rgb <0.4, 0.4, 0.5>] [1 rgb 0.1] } scale 0.6 } }
