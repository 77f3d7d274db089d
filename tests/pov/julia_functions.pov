// julia_functions.pov: julia_fractal's hypercomplex functions: exp, ln, sin, asin, cos, acos,
// tan, atan, sinh, asinh, cosh, acosh, tanh, atanh and pwr, one each.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -30> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -30> color rgb 1 }
light_source { <12, 6, -8> color rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }
#declare C = <0.35, 0.2, 0.1, 0.05>;
#macro Place(X, Y) rotate <30, 20, 0> translate <X, Y, 0> pigment { rgb <0.6 + X / 40, 0.6 + Y / 30, 0.7> } #end
julia_fractal { C hypercomplex exp max_iteration 5 precision 10 Place(-9, 6) }
julia_fractal { C hypercomplex ln max_iteration 5 precision 10 Place(-3, 6) }
julia_fractal { C hypercomplex sin max_iteration 5 precision 10 Place(3, 6) }
julia_fractal { C hypercomplex asin max_iteration 5 precision 10 Place(9, 6) }
julia_fractal { C hypercomplex cos max_iteration 5 precision 10 Place(-9, 0) }
julia_fractal { C hypercomplex acos max_iteration 5 precision 10 Place(-3, 0) }
julia_fractal { C hypercomplex tan max_iteration 5 precision 10 Place(3, 0) }
julia_fractal { C hypercomplex atan max_iteration 5 precision 10 Place(9, 0) }
julia_fractal { C hypercomplex sinh max_iteration 5 precision 10 Place(-9, -6) }
julia_fractal { C hypercomplex asinh max_iteration 5 precision 10 Place(-3, -6) }
julia_fractal { C hypercomplex cosh max_iteration 5 precision 10 Place(3, -6) }
julia_fractal { C hypercomplex acosh max_iteration 5 precision 10 Place(9, -6) }
julia_fractal { C hypercomplex tanh max_iteration 5 precision 10 Place(-6, -11) }
julia_fractal { C hypercomplex atanh max_iteration 5 precision 10 Place(0, -11) }
julia_fractal { C hypercomplex pwr(2, 0.5) max_iteration 5 precision 10 Place(6, -11) }
