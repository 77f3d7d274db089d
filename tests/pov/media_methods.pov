// media_methods: method 2 and method 3 without jitter side by side on the same patterned
// emitting and absorbing medium, with a low and a high aa_level.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right x * 8 up y * 6 }
#declare D = density { spherical density_map { [0 rgb 0] [0.5 rgb <1, 0.6, 0.2>] [1 rgb 1] } scale 1.4 }
sphere { 0, 1.4 pigment { rgbt 1 } hollow translate <-2, 1.5, 0>
  interior { media { method 2 intervals 4 samples 3 emission 0.8 absorption 0.6 density { D } } } }
sphere { 0, 1.4 pigment { rgbt 1 } hollow translate <2, 1.5, 0>
  interior { media { method 2 intervals 1 samples 8 emission 0.8 absorption 0.6 density { D } } } }
sphere { 0, 1.4 pigment { rgbt 1 } hollow translate <-2, -1.5, 0>
  interior { media { method 3 samples 4 aa_level 1 aa_threshold 0.05 emission 0.8 absorption 0.6 density { D } } } }
sphere { 0, 1.4 pigment { rgbt 1 } hollow translate <2, -1.5, 0>
  interior { media { method 3 samples 4 aa_level 5 aa_threshold 0.05 emission 0.8 absorption 0.6 density { D } } } }
plane { -z, -3 pigment { checker rgb <0.2, 0.3, 0.5> rgb <0.5, 0.6, 0.8> scale 0.5 } finish { ambient 1 diffuse 0 } }
