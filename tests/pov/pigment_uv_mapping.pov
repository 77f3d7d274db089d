// uv_mapping inside a pigment: a mesh2 with uv_vectors, and a plain object (uv = x, y)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 10, -10> color rgb 1 }
mesh2 {
  vertex_vectors { 4, <-1.5,0,0>, <1.5,0,0>, <1.5,2,0>, <-1.5,2,0> }
  uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  uv_indices { 2, <0,1,2>, <0,2,3> }
  pigment { uv_mapping checker color rgb <1,0.2,0.1> color rgb 1 scale 0.25 }
  translate z*0.5
}
plane { y, 0 pigment { uv_mapping spiral2 8 color_map { [0.5 rgb <0.2,0.2,0.5>] [0.5 rgb 0.9] } } }
