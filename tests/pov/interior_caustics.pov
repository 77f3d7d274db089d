// interior caustics: fake caustics brighten the shadow of a transparent object where its
// (bumped) normal faces the light: every layer multiplies the light let through by
// 1 + |n . l|^(45 caustics). A bumped glass sheet, a smooth glass sphere and a two-layer
// box with a patterned texture.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 6, -9> look_at <0, 0.5, 0> angle 60 }
light_source { <2, 30, -5> color rgb 1 }
plane { y, 0 pigment { rgb 0.5 } finish { ambient 0.1 diffuse 0.7 } }
plane { y, 4 hollow
	pigment { rgbf <0.7, 0.7, 1, 0.9> }
	interior { ior 1.1 caustics 1.0 }
	normal { bumps 0.5 scale 0.5 }
	clipped_by { box { <-6, 3, -1>, <0, 5, 6> } }
}
sphere { <2, 1.2, 0>, 1
	pigment { rgbf <1, 0.9, 0.8, 0.8> }
	interior { ior 1.5 caustics 0.3 }
}
box { <-1, 0.1, -3>, <1, 1, -2>
	texture { pigment { checker rgbt <1, 0.5, 0.5, 0.6>, rgbf <0.5, 1, 0.5, 0.8> scale 0.3 }
		normal { wrinkles 0.8 scale 0.2 } }
	texture { pigment { rgbt <1, 1, 1, 0.9> } normal { dents 0.5 scale 0.3 } }
	interior { caustics 0.5 }
}
