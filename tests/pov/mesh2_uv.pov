// mesh2: vertex_vectors, normal_vectors with normal_indices (smooth faces, then flat ones), uv_vectors with uv_indices, texture_list with per-face indices, uv_mapping of patterns, a transformed copy (its uv-mapped textures do not move), inside_vector
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.8, 0> angle 50 }
light_source { <-20, 30, -25> color rgb 1 }
light_source { <25, 10, -5> color rgb 0.4 }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
// a square pyramid with smooth sides, uv-mapped checker
#declare Pyr = mesh2 {
  vertex_vectors { 5, <-1,0,-1>, <1,0,-1>, <1,0,1>, <-1,0,1>, <0,1.5,0> }
  normal_vectors { 5, <-1,0.5,-1>, <1,0.5,-1>, <1,0.5,1>, <-1,0.5,1>, <0,1,0> }
  uv_vectors { 5, <0,0>, <1,0>, <1,1>, <0,1>, <0.5,0.5> }
  face_indices { 6, <0,1,4>, <1,2,4>, <2,3,4>, <3,0,4>, <0,2,1>, <0,3,2> }
  inside_vector y
}
object { Pyr uv_mapping texture { pigment { checker color rgb <1,0.3,0.1> color rgb 1 scale 0.125 } finish { phong 0.5 } }
  rotate 20*y translate <-3, 0.01, 0> }
object { Pyr uv_mapping texture { pigment { radial frequency 6 color_map { [0 rgb <0.1,0.2,1>] [1 rgb 1] } rotate 90*x } }
  scale <1.2, 1.4, 1.2> rotate -30*y translate <3, 0.01, 0> }
// a wavy grid: texture_list, normal_indices for the first half only, uv_indices
mesh2 {
  vertex_vectors { 12,
    <0,0,0>, <1,0.3,0>, <2,0,0>, <3,0.3,0>,
    <0,0.3,1>, <1,0,1>, <2,0.3,1>, <3,0,1>,
    <0,0,2>, <1,0.3,2>, <2,0,2>, <3,0.3,2> }
  normal_vectors { 3, <0.3,1,0>, <-0.3,1,0>, <0,1,0.3> }
  uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }
  texture_list { 3,
    texture { pigment { color rgb <1,0.8,0.2> } finish { phong 0.8 } }
    texture { pigment { checker color rgb <0.2,0.8,0.3> color rgb <0.1,0.3,0.1> scale 0.25 } }
    texture { pigment { gradient x color_map { [0 rgb <1,0,0.5>] [1 rgb <0.3,0,1>] } } }
  }
  face_indices { 12,
    <0,1,5>,0, <0,5,4>,1, <1,2,6>,2, <1,6,5>,0, <2,3,7>,1, <2,7,6>,2,
    <4,5,9>,0, <4,9,8>,1, <5,6,10>,2, <5,10,9>,0, <6,7,11>,1, <6,11,10>,2 }
  uv_indices { 12,
    <0,1,2>, <0,2,3>, <0,1,2>, <0,2,3>, <0,1,2>, <0,2,3>,
    <0,1,2>, <0,2,3>, <0,1,2>, <0,2,3>, <0,1,2>, <0,2,3> }
  normal_indices { 6, <0,1,2>, <0,2,1>, <1,0,2>, <1,2,0>, <2,0,1>, <2,1,0> }
  uv_mapping
  scale 0.9 translate <-1.4, 0.1, -3.2>
}
