// parametric.pov: POV-Ray 3.7's parametric surface: its sample and flower templates (precompute x,y,z; the flower has points whose normal is degenerate, black in POV-Ray), a sphere contained_by a sphere with max_gradient and no precompute, and a screw precomputing x and z only, rotated and non-uniformly scaled.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.6, 0> angle 55 }
light_source { <-3, 6, -5> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker rgb 0.8 rgb 0.4 } }
parametric {
	function { u*v*sin (15*v) }, function { v }, function { u*v*cos (15*v) }
	<0,0>, <1,1>
	contained_by { box { <-1,-1,-1>, <1,1,1> } }
	accuracy 0.005 precompute 15 x,y,z
	rotate 180*x translate <-2.2, 1, 0>
	pigment { rgb <1, 0.9, 0.7> } }
parametric {
	function { u*v*sin (10*v) } function { v*pow(2,u) } function { u*v*cos (10*v) }
	<0,0>, <5,5>
	contained_by { box { <-0.6,-1,-0.6>, <0.6,1,0.6> } }
	accuracy 0.01 precompute 15 x,y,z
	scale 1.5 translate <0, 0, 0>
	pigment { rgb <0.7, 1, 0.7> } finish { phong 0.5 } }
parametric {
	function { 0.8*cos(u)*cos(v) } function { 0.8*sin(v) } function { 0.8*sin(u)*cos(v) }
	<0, -pi/2>, <2*pi, pi/2>
	contained_by { sphere { 0, 0.85 } }
	max_gradient 2 accuracy 0.02
	translate <2.2, 0.3, 0.5>
	pigment { rgb <0.6, 0.7, 1> } finish { phong 0.6 } }
parametric {
	function { u*v*sin(15*v) } function { v } function { u*v*cos(15*v) }
	<0,-1>,<1,1>
	contained_by { box { <-1,-1,-1>, <1,1,1> } }
	max_gradient 5 accuracy 0.01 precompute 12 x,z
	scale <0.5, 0.4, 0.7> rotate <20, 30, 0> translate <1.2, -0.4, -2>
	pigment { rgb <1, 0.6, 0.6> } finish { phong 0.5 } }
