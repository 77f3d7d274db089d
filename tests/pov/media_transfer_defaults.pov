// Default density maps of POV-Ray's coloured patterns (wood, marble, agate, radial; spotted is
// grey), block lists of densities (hexagon, brick: POV-Ray rejects them without entries,
// "Missing pigment"), and an average of a colour, a colour-mapped granite and bozo (owner:
// transfer). POV-Ray and nimbus agree exactly (inf dB).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0,0,-10> look_at 0 right 8*x up 6*y }
background { rgb 0 }
#macro B(X, Y, D) box { -1, 1 pigment { rgbt 1 } hollow interior { media { emission 0.7 density { D } } } translate <X, Y, 0> } #end
#declare D1 = density { wood scale 0.3 }
#declare D2 = density { marble scale 0.5 }
#declare D3 = density { agate }
#declare D4 = density { radial frequency 2 }
#declare D5 = density { hexagon density { rgb <1,0,0> } density { rgb <0,1,0> } density { rgb <0,0,1> } scale 0.4 }
#declare D6 = density { brick density { rgb 0.3 } density { rgb <1,0.5,0> } scale 0.1 }
#declare D7 = density { average density_map { [1 rgb <1,0,0>] [2 granite color_map { [0 rgb 0] [1 rgb <0,1,1>] }] [1 bozo] } }
#declare D8 = density { spotted scale 0.3 }
B(-3, 1.5, D1) B(-1, 1.5, D2) B(1, 1.5, D3) B(3, 1.5, D4)
B(-3, -1.5, D5) B(-1, -1.5, D6) B(1, -1.5, D7) B(3, -1.5, D8)
