// cam_cylinder3.pov: POV-Ray's cylinder3 camera (camera { cylinder 3 angle 200 }) over a ring of coloured
// spheres and pillars around the camera, a checkered floor and a sky gradient, so every
// direction it maps shows something.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
	cylinder 3 angle 200
	location <0, 1, 0>
	look_at <0.3, 1.2, 3>
	right x * 4 / 3
}
light_source { <-20, 30, -10> rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.9, 1>] [1 rgb <0.2, 0.35, 0.8>] } } }
plane { y, 0 pigment { checker rgb 0.9, rgb 0.2 } }
#declare I = 0;
#while (I < 12)
	sphere { <4 * sin(I * pi / 6), 0.8 + 0.3 * mod(I, 3), 4 * cos(I * pi / 6)>, 0.7
		pigment { rgb <0.5 + 0.5 * sin(I), 0.5 + 0.5 * cos(I), 0.5 + 0.5 * sin(2 * I)> } }
	cylinder { <6 * sin(I * pi / 6 + 0.26), 0, 6 * cos(I * pi / 6 + 0.26)>,
		<6 * sin(I * pi / 6 + 0.26), 4, 6 * cos(I * pi / 6 + 0.26)>, 0.3 pigment { rgb 0.8 } }
	#declare I = I + 1;
#end
