// number_of_waves_1.pov: global_settings { number_of_waves 1 } in ripples and waves pigments
// (top) and normals (bottom). POV-Ray reads it when rendering, so the last global_settings
// counts wherever it stands (measured): here it comes after the objects.
#version 3.7;
global_settings { number_of_waves 7 }
camera { orthographic location <0,0,-5> look_at 0 right 4*x up 3*y }
light_source { <-3,4,-6> rgb 1 }
#declare F = finish { ambient 0.2 diffuse 0.8 specular 0.4 }
box { <-2,0,0>, <0,1.5,1> pigment { ripples color_map { [0 rgb 0] [1 rgb <1,0.8,0.3>] } scale 0.5 } finish { F } }
box { <0,0,0>, <2,1.5,1> pigment { waves color_map { [0 rgb 0] [1 rgb <0.3,0.8,1>] } scale 0.5 } finish { F } }
box { <-2,-1.5,0>, <0,0,1> pigment { rgb 0.8 } normal { ripples 0.8 scale 0.4 } finish { F } }
box { <0,-1.5,0>, <2,0,1> pigment { rgb 0.8 } normal { waves 0.8 frequency 2 scale 0.4 } finish { F } }
global_settings { assumed_gamma 1 number_of_waves 1 }
