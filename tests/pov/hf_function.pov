// height_field { function W, H { } }: a float function (smooth, with hierarchy off) and a
// pigment function (its grey), values outside 0..1 wrapping as POV-Ray stores them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -4.5> look_at <0, 0.2, 0.3> angle 55 }
light_source { <-5, 8, -4> rgb 1 }
light_source { <5, 3, -6> rgb 0.3 shadowless }
plane { y, -0.05 pigment { rgb 0.6 } }
#declare F = function { 0.45 + 0.3 * sin(x * 9) * cos(y * 7) + 0.1 * sin((x - y) * 23) }
height_field { function 40, 30 { F(x, y, z) } smooth hierarchy off
	translate <-0.5, 0, -0.5> scale <2.2, 1, 2.2> translate <-1.2, 0, 0.6>
	pigment { rgb <0.9, 0.7, 0.4> } finish { phong 0.5 } }
height_field { function 41, 33 { pigment { bozo color_map { [0 rgb 0.1] [1 rgb <1, 0.6, 0.9>] } scale 0.2 } }
	translate <-0.5, 0, -0.5> scale <2, 0.7, 2> rotate 30*y translate <1.2, 0, 0.6>
	pigment { rgb <0.5, 0.8, 0.5> } }
height_field { function 24, 20 { x * 1.3 - 0.1 } water_level 0.05
	translate <-0.5, 0, -0.5> scale <1.6, 0.5, 1.2> translate <0, 0, -1.3>
	pigment { rgb <0.5, 0.6, 1> } }
