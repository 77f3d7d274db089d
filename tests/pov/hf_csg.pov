// height_field as a solid: in a difference and an intersection (POV-Ray's inside test,
// water_level included), inverse, clipped_by, and as a clip of another object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -5.5> look_at <0, 0.3, 0> angle 50 }
light_source { <-4, 9, -7> rgb 1 }
light_source { <6, 4, -3> rgb 0.3 shadowless }
plane { y, -0.3 pigment { checker rgb 0.8 rgb 0.5 } }
#declare HF = height_field { png "hf_grey16.png" water_level 0.2 translate <-0.5, 0, -0.5> scale <2, 1, 2> }
difference {
	object { HF }
	sphere { <0.3, 0.9, -0.2>, 0.7 }
	translate <-1.3, 0, 1>
	pigment { rgb <0.9, 0.6, 0.3> } finish { phong 0.4 }
}
intersection {
	object { HF }
	cylinder { <0, -1, 0>, <0, 2, 0>, 0.8 }
	rotate 40*y translate <1.3, 0, 1>
	pigment { rgb <0.4, 0.8, 0.5> }
}
object { HF clipped_by { box { <-0.9, -1, -0.9>, <0.5, 2, 0.9> } } inverse
	translate <-1.3, 0, -1.4> pigment { rgb <0.7, 0.7, 1> } }
box { <-0.8, 0.25, -0.75>, <0.85, 1.2, 0.8>
	clipped_by { object { HF scale 0.9 } }
	translate <1.3, 0, -1.3> pigment { rgb <1, 0.8, 0.6> } }
