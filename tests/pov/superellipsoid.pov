// superellipsoid.pov: superellipsoid { <e, n> } with several exponents, transformed, in CSG and clipped.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -14> look_at <0, -0.2, 0> angle 48 }
light_source { <-10, 20, -15> color rgb 1 }
light_source { <12, 6, -8> color rgb 0.3 }
background { rgb <0.1, 0.1, 0.15> }
plane { y, -1.5 pigment { checker rgb 0.75 rgb 0.35 } }
#declare Row = 2.6;
superellipsoid { <1, 1> translate <-2*Row, 0, 2> pigment { rgb <1, 0.4, 0.3> } }
superellipsoid { <0.1, 0.1> rotate <10, 30, 0> translate <-Row, 0, 2> pigment { rgb <0.4, 0.9, 0.4> } }
superellipsoid { <0.25, 1> rotate 90*x translate <0, 0, 2> pigment { rgb <0.4, 0.5, 1> } }
superellipsoid { <1, 0.25> rotate <-30, 20, 0> translate <Row, 0, 2> pigment { rgb <1, 1, 0.3> } }
superellipsoid { <2, 2> scale 1.1 translate <2*Row, 0, 2> pigment { rgb <1, 0.5, 1> } }
superellipsoid { <3, 0.5> scale <1.2, 0.8, 1> rotate 40*y translate <-1.8*Row, -0.4, -1.5> pigment { rgb <0.3, 0.9, 0.9> } }
difference {
	superellipsoid { <0.2, 0.2> }
	superellipsoid { <0.5, 0.5> scale 0.8 translate <0.5, 0.5, -0.5> }
	rotate <0, -30, 0> translate <-0.6*Row, -0.4, -1.5> pigment { rgb <0.9, 0.7, 0.5> } }
superellipsoid { <0.6, 0.3> clipped_by { plane { y, 0.3 } } scale 1.2 rotate 20*y
	translate <0.6*Row, -0.4, -1.5> pigment { rgb <0.8, 0.8, 0.9> } }
superellipsoid { <1.5, 0.05> scale <1, 0.6, 1> rotate <60, 0, 20> translate <1.8*Row, -0.3, -1.5> pigment { rgb <0.9, 0.3, 0.6> } }
