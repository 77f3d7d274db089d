// interior_texture: a sphere cut open by clipped_by shows its inside in another texture, so
// does an open cylinder; an inverse sphere's inside and outside swap places; a difference
// keeps its cut faces in the outer texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.7, 0> angle 55 }
light_source { <-4, 8, -5> color rgb 1 }
light_source { <0, 1, 0> color rgb 0.4 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, 0 pigment { rgb 0.6 } }
sphere { <-1.2, 1, 0>, 1
	clipped_by { plane { <0, 1, -1>, 0.3 translate <-1.2, 1, 0> } }
	texture { pigment { rgb <0.9, 0.4, 0.1> } finish { phong 0.4 } }
	interior_texture { pigment { checker rgb <0.2, 0.4, 1>, rgb 1 scale 0.25 } }
}
cylinder { <1.3, 0.01, 0>, <1.3, 1.4, 0>, 0.7 open
	texture { pigment { rgb <0.3, 0.8, 0.3> } }
	interior_texture { pigment { rgb <1, 1, 0.2> } finish { ambient 0.3 } }
	rotate -20*x translate <0, 0.2, 0>
}
sphere { <0.6, 0.4, -1.8>, 0.4 inverse
	texture { pigment { rgb <1, 0.3, 0.6> } }
	interior_texture { pigment { rgb <0.3, 1, 1> } }
}
difference {
	box { <-0.4, 0, 1>, <0.6, 1.2, 2> }
	sphere { <0.1, 1.2, 1.2>, 0.5 }
	texture { pigment { rgb <0.8, 0.8, 0.9> } }
	interior_texture { pigment { rgb <1, 0, 0> } }
}
