// julia_quaternion.pov: julia_fractal in quaternion algebra, sqr and cube, with slice, precision,
// max_iteration, transforms, a clip and an intersection with a box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -9> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
light_source { <12, 6, -8> color rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }
plane { y, -2 pigment { checker rgb 0.75 rgb 0.35 } }
julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 8 precision 15
	translate <-2.2, 1, 0> pigment { rgb <1, 0.5, 0.3> } finish { phong 0.6 } }
julia_fractal { <-0.03, 0.5, -0.2, -0.5> quaternion cube max_iteration 8 precision 15
	scale 1.3 rotate <20, 60, 0> translate <0, 1, 0> pigment { rgb <0.4, 0.9, 0.5> } }
julia_fractal { <0.33, 0.54, 0.52, 0.32> max_iteration 6 precision 30 slice <0.2, 0.1, 0.3, 1>, 0.2
	rotate <-40, 30, 0> translate <2.2, 1, 0> pigment { rgb <0.4, 0.6, 1> } }
intersection {
	julia_fractal { <-0.54, 0.57, 0.0, -0.37> max_iteration 8 precision 20 cube }
	box { <-3, -3, -3>, <3, 3, 0.1> }
	rotate <0, 30, 110> translate <-1.5, -1, -0.5> pigment { rgb <0.9, 0.8, 0.4> } }
julia_fractal { <0.2, 0.2, 0.5, 0.1> max_iteration 7 precision 25 clipped_by { plane { y, 0.2 } }
	scale <1.2, 1, 1> translate <1.6, -1, -0.5> pigment { rgb <0.9, 0.4, 0.8> } }
