// sphere_sweep_csg.pov: sphere_sweeps transformed (rotated, non-uniformly scaled), in a difference (their inside test), clipped, a helix of 40 linear segments, and a mirror capsule.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.6, 0> angle 50 }
light_source { <-6, 10, -8> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.35 }
background { rgb <0.15, 0.15, 0.2> }
plane { y, -1 pigment { checker rgb 0.75 rgb 0.35 } }
// a helix: many linear segments whose radius grows
sphere_sweep { linear_spline 41,
	#for (i, 0, 40) <cos(i * pi / 8), i / 20 - 0.8, sin(i * pi / 8)>, 0.05 + i / 400 #end
	pigment { rgb <1, 0.5, 0.2> } finish { phong 0.6 }
	translate <-3, 0, 0.5> }
// a cubic sweep cut by a box, and a box cut by a linear sweep
difference {
	sphere_sweep { cubic_spline 5, <-1, 0, 0>, 0.3, <-0.5, 0.5, 0>, 0.5, <0.5, 0, 0>, 0.4,
		<1, 0.6, 0>, 0.3, <1.5, 0, 0>, 0.2 }
	box { <-2, 0.35, -2>, <2, 2, -0.1> }
	pigment { rgb <0.3, 0.6, 1> } finish { phong 0.8 }
	rotate <0, 20, 10> translate <0.3, 0.4, -1> }
difference {
	box { <-0.7, -0.7, -0.7>, <0.7, 0.7, 0.7> }
	sphere_sweep { linear_spline 3, <-1, -1, -1>, 0.35, <0, 0.2, 0>, 0.5, <1, 1, -1>, 0.25 }
	pigment { rgb <0.9, 0.9, 0.4> }
	rotate 25*y translate <3, 0, 1> }
// non-uniform scale after a rotation, clipped
sphere_sweep { b_spline 6, <-1, 0, 0>, 0.4, <-0.5, 1, 0>, 0.3, <0, 0, 0>, 0.5, <0.5, 1, 0>, 0.3,
	<1, 0, 0>, 0.4, <1.5, 1, 0>, 0.2
	clipped_by { plane { z, 0.1 } }
	pigment { rgb <0.5, 1, 0.5> } finish { phong 0.5 }
	rotate 30*y scale <1.2, 0.7, 1> translate <0.8, -0.3, 2.5> }
// a mirror tube of two equal spheres (a capsule)
sphere_sweep { linear_spline 2, <-1.5, 0, 0>, 0.3, <1.5, 0, 0>, 0.3
	pigment { rgb 0.2 } finish { reflection 0.6 phong 1 }
	translate <0, 1.9, -2> }
