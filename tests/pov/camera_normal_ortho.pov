// Camera normals on an orthographic camera and a fisheye-free angular one are evaluated
// at the camera type's own image coordinates; here an orthographic view with waves.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  orthographic
  location <0, 2, -8>
  look_at <0, 1, 0>
  normal { waves 0.3 frequency 3 }
}
light_source { <-10, 20, -15> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } }
sphere { <0, 1, 0>, 1.5 pigment { color rgb <0.3, 1, 0.2> } finish { phong 0.8 } }
