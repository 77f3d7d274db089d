// sphere_sweep_splines.pov: POV-Ray's three sphere_sweep templates (linear_spline, cubic_spline and b_spline, tolerance 0.1) side by side, casting shadows on a floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -6.5> look_at <0, 0.9, 0> angle 50 }
light_source { <-3, 5, -4> color rgb 1 }
light_source { <4, 2, -3> color rgb 0.4 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 scale 0.5 } }
sphere_sweep { linear_spline 4,
	<-0.50, 1.00, 0>, 0.25 <-0.50, 0.00, 0>, 0.15 < 0.50, 0.00, 0>, 0.25 < 0.50, 1.00, 0>, 0.15
	texture { pigment { color rgb <1, 0.15, 0> } finish { phong 1 } }
	translate <-1.6, 0.5, 0> }
sphere_sweep { cubic_spline 6,
	< 0.50, 1.00, 0>, 0.35, <-0.50, 1.00, 0>, 0.25, <-0.50, 0.00, 0>, 0.15,
	< 0.50, 0.00, 0>, 0.25, < 0.50, 1.00, 0>, 0.15, <-0.50, 1.00, 0>, 0.10
	tolerance 0.1
	texture { pigment { color rgb <0.99, 0.75, 0> } finish { phong 1 } }
	translate <0, 0.5, 0> }
sphere_sweep { b_spline 6,
	< 0.50, 1.00, 0>, 0.35, <-0.50, 1.00, 0>, 0.25, <-0.50, 0.00, 0>, 0.15,
	< 0.50, 0.00, 0>, 0.25, < 0.50, 1.00, 0>, 0.15, <-0.50, 1.00, 0>, 0.10
	tolerance 0.1
	texture { pigment { color rgb <0.69, 0.99, 0.15> } finish { phong 1 } }
	translate <1.6, 0.5, 0> }
