// Mesh faces with a texture per vertex, blended across the face: mesh's texture_list { A, B, C }
// and mesh2's three texture indices after a face; the shadows blend their filters too.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0.5,-3> look_at <0,0.3,0> }
light_source { <3,5,-4> rgb 1 }
#declare R = texture { pigment { rgb <1,0,0> } }
#declare G = texture { pigment { rgb <0,1,0> } finish { phong 1 } }
#declare B = texture { pigment { checker rgb <0,0,1> rgb 1 scale 0.1 } }
#declare T = texture { pigment { rgbt <1,1,0,0.7> } }
mesh { triangle { <-1.5,0,0>, <-0.2,0,0>, <-0.8,1.2,0> texture_list { R, G, B } }
       triangle { <-0.1,0,0>, <1.2,0,0>, <0.6,1.2,0> texture { G } } }
mesh2 { vertex_vectors { 4, <0.2,-0.8,-0.5>, <1.5,-0.8,-0.5>, <0.9,0.3,-0.5>, <1.6,0.3,-0.2> }
        texture_list { 4, texture { R }, texture { G }, texture { B }, texture { T } }
        face_indices { 2, <0,1,2>, 0, 1, 2, <1,3,2>, 3, 1, 0 } }
plane { y, -1 pigment { rgb 0.8 } }
