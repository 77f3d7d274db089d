// mesh_camera distribution type 3 (POV-Ray reads mesh2 here with the mesh syntax): each pixel's uv coordinate is looked up on the faces'
// uv triangles (a two-face quad bent along its diagonal), with interpolated normals
// (smooth) and rays from the surface along them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  mesh_camera {
    1 3
    mesh {
      smooth_triangle { <-2, -1.5, -6>, <-0.2, -0.1, 1>, <2, -1.5, -5>, <0.2, -0.1, 1>,
                        <2, 1.5, -6>, <0.2, 0.1, 1> uv_vectors <0, 0>, <1, 0>, <1, 1> }
      smooth_triangle { <-2, -1.5, -6>, <-0.2, -0.1, 1>, <2, 1.5, -6>, <0.2, 0.1, 1>,
                        <-2, 1.5, -5>, <-0.2, 0.1, 1> uv_vectors <0, 0>, <1, 1>, <0, 1> }
    }
    smooth
  }
}
light_source { <2, 4, -3> color rgb 1 }
sphere { 0, 1 pigment { checker color rgb <1, 0.4, 0.2> color rgb 0.9 scale 0.25 } }
plane { y, -1 pigment { checker color rgb 0.2 color rgb 0.8 } }
