// Normals inside patterned textures: checker texture lists and a texture_map whose entries
// carry bumps and slope normals, under non-uniform scales and rotations of the parent.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at 0 angle 50 }
light_source { <-6, 10, -8> rgb 1 }
background { rgb <0.15, 0.2, 0.3> }
#declare A = texture { pigment { rgb <0.9,0.4,0.2> } normal { bumps 1 scale 0.2 } finish { phong 0.8 } }
#declare B = texture { pigment { rgb <0.2,0.5,0.9> } normal { gradient y 1 scale 0.3 } finish { specular 0.6 } }
plane { y, -1 texture { checker texture { A } texture { B } scale <0.5, 1, 2> rotate y*30 } }
sphere { 0, 1 texture { gradient x texture_map { [0.3 A] [0.7 B] } scale <0.5, 1, 1> rotate <20, 30, 40> } }
