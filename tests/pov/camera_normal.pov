// A camera normal: bumps perturb every primary ray (at its image-plane point), so the
// scene looks through rippled glass; the orthographic view adds wrinkles on top.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 2, -8>
  look_at <0, 1, 0>
  angle 50
  normal { bumps 0.4 scale 0.05 }
}
light_source { <-10, 20, -15> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0.3, 0.2> } finish { phong 0.8 } }
box { <1.5, 0, -1>, <3, 2, 1> pigment { color rgb <0.2, 0.5, 1> } }
