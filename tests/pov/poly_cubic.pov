// poly_cubic.pov: cubic { <20 coefficients> } and poly { 3, ... }: POV-Ray's term order is x^3, x^2y,
// x^2z, x^2, xy^2, xyz, xy, xz^2, xz, x, y^3, y^2z, y^2, yz^2, yz, y, z^3, z^2, z, 1.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -10> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -15> color rgb 1 }
light_source { <12, 6, -8> color rgb 0.3 }
background { rgb <0.15, 0.1, 0.1> }
plane { y, -2 pigment { checker rgb 0.7 rgb 0.35 scale 1.5 } }
// x^3 + y^3 + z^3 = 1, clipped to a box
cubic { <1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, -1>
	clipped_by { box { -1.5, 1.5 } } bounded_by { clipped_by }
	rotate <-20, 30, 0> translate <-2.8, 0.5, 0> pigment { rgb <1, 0.5, 0.2> } }
// the monkey saddle z = x^3 - 3 x y^2 (with sturm)
cubic { <1, 0, 0, 0, -3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0> sturm
	clipped_by { sphere { 0, 1.2 } } bounded_by { clipped_by }
	rotate -90*x translate <0, 0.4, 0> pigment { rgb <0.3, 0.8, 0.4> } }
// Cayley's nodal cubic 4 (x^2 + y^2 + z^2) + 16 x y z = 1, as a poly of order 3
poly { 3, <0, 0, 0, 4, 0, 16, 0, 0, 0, 0, 0, 0, 4, 0, 0, 0, 0, 4, 0, -1>
	clipped_by { box { -1.3, 1.3 } } bounded_by { clipped_by }
	scale 1.1 rotate <10, 20, 0> translate <2.8, 0.3, 0> pigment { rgb <0.4, 0.5, 1> } }
// an unbounded cubic cylinder y = x^3 - x, cut by a plane below the floor's horizon
intersection {
	cubic { <1, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0> }
	box { <-1.6, -1.5, -1>, <1.6, 1.5, 1> }
	scale 0.6 translate <0, -1.2, -3> pigment { rgb <0.9, 0.9, 0.3> } }
// POV-Ray 3.7's polynomial { order, xyz(i, j, k): coefficient ... } form of a cubic
polynomial { 3, xyz(2, 0, 0): 1, xyz(0, 2, 0): 1, xyz(0, 0, 2): 1, xyz(1, 1, 1): 1.5, xyz(0, 0, 0): -0.4
	clipped_by { sphere { 0, 1.5 } } bounded_by { clipped_by }
	rotate 30*y translate <2.6, -1.4, -3> pigment { rgb <0.9, 0.5, 0.8> } }
