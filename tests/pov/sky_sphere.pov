// sky_sphere: two layered pigments (the second seen through the first's transparent
// parts), a transform on the sky_sphere, and a colour_map with filter and transmit.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 2.2, 0> angle 70 }
light_source { <-6, 10, -8> rgb 1 }
sky_sphere {
	pigment { gradient y color_map { [0 rgb <0.9, 0.6, 0.3>] [0.3 rgb <0.2, 0.4, 0.8>] [1 rgb <0, 0.1, 0.4>] } }
	pigment { bozo color_map { [0 rgbt 1] [0.5 rgbt 1] [0.7 rgbt <1, 1, 1, 0.3>] [1 rgb 1] } scale <0.3, 0.1, 0.3> }
	rotate 20*z
}
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } finish { reflection 0.3 } }
sphere { <0, 1, 0>, 1 pigment { rgb 1 } finish { reflection 0.8 } }
