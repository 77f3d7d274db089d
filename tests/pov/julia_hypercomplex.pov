// julia_hypercomplex.pov: julia_fractal in hypercomplex algebra: sqr, cube and reciprocal, with
// slice and transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -10> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
light_source { <12, 6, -8> color rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }
julia_fractal { <-.745, 0, .113, .05> hypercomplex max_iteration 9 precision 20
	rotate <135, -30, 0> translate <-2.4, 1, 0> pigment { rgb <1, 0.5, 0.3> } finish { phong 0.8 } }
julia_fractal { <0.2, 0.1, 0.59, -0.2> hypercomplex sqr max_iteration 7 precision 20
	scale 1.2 rotate <83, 0, -70> translate <0.4, 1.2, 0> pigment { rgb <0.4, 0.9, 0.5> } }
julia_fractal { <-0.4, 0.3, 0.2, 0.1> hypercomplex cube max_iteration 6 precision 20
	rotate <30, 20, 0> translate <2.6, 1, 0> pigment { rgb <0.4, 0.6, 1> } }
julia_fractal { <0.3, 0.2, 0.1, 0.3> hypercomplex reciprocal max_iteration 5 precision 20
	slice <0, 0, 0.3, 1>, 0.1 scale 0.5 rotate <20, 40, 0> translate <-1.2, -1.4, 0>
	pigment { rgb <0.9, 0.8, 0.4> } }
julia_fractal { <0.35, 0.0, 0.1, 0.0> hypercomplex max_iteration 12 precision 40
	scale 0.8 rotate <-60, 10, 0> translate <1.6, -1.4, 0> pigment { rgb <0.9, 0.4, 0.8> } }
