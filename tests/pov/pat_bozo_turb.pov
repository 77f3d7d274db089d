// Pattern-heavy: bozo with turbulence (classic and warp) and its default map (bench scene).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 angle 60 }
light_source { <-5, 8, -10> rgb 1 }
plane { -z, -1 pigment { bozo turbulence 0.6 octaves 5 color_map { [0 rgb <0.1, 0.2, 0.6>] [0.5 rgb 1] [1 rgb <0.6, 0.1, 0.1>] } scale 0.7 } finish { ambient 0.2 } }
sphere { <-2, 0, 0>, 0.9 pigment { bozo turbulence 0.8 scale 0.4 } }
sphere { < 0, 0, 0>, 0.9 pigment { bozo scale 0.5 warp { turbulence <0.5, 0.3, 0.2> octaves 4 omega 0.6 lambda 2.5 } noise_generator 3 color_map { [0 rgb 0] [1 rgb <1, 0.8, 0.2>] } } }
sphere { < 2, 0, 0>, 0.9 pigment { bozo turbulence 0.5 noise_generator 1 sine_wave frequency 2 color_map { [0 rgb <0, 0.4, 0>] [1 rgb <0.9, 1, 0.8>] } scale 0.3 } }
