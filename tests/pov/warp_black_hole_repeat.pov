// warp_black_hole_repeat: repeated black holes. POV-Ray's parser raises the centre to at
// least the radius and the repeat to at least centre + radius + uncertainty on the axes
// that repeat only (here z does not, so the holes stay centred on z = 0); `turbulence`
// moves each block's centre by the pattern random table times the vector.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -15> direction 3*z }
light_source { <300, 500, -500> color rgb 0.65 }
light_source { <-50, 10, -500> color rgb 0.65 }
box { <-7, 0, 0>, <7, 3, 1>
	pigment { checker rgb 1, rgb 0 scale 0.25
		warp { black_hole <0, 0, 0>, 0.5 falloff 3 strength 0.75 inverse repeat <2, 1.5, 0> } }
	finish { ambient 0.3 } }
box { <-7, -3, 0>, <7, 0, 1>
	pigment { gradient x color_map { [0 rgb <1, 0.8, 0.2>] [1 rgb <0.1, 0.2, 0.6>] } scale 0.5
		warp { black_hole <0.15, 0.125, 0>, 0.5 falloff 7 strength 1.0 repeat <1.25, 1.25, 0>
			turbulence <0.25, 0.25, 0> inverse } }
	finish { ambient 0.3 } }
