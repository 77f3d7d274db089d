// Focal blur with blur_samples min, max (10, 80: the 37-point grid and 43 Halton points
// on the disc), a stricter confidence and variance, no focal_point (the focus is then the
// direction's length after look_at) and a rotated camera.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 3, -6>
  direction z * 4
  look_at <0, 0.5, 0>
  aperture 0.3
  blur_samples 10, 80
  confidence 0.95
  variance 1/2000
  rotate y * 20
}
light_source { <10, 20, -15> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.1 scale 0.5 } }
box { <-1, 0, -1>, <1, 1, 1> rotate y * 30 pigment { color rgb <1, 0.8, 0.2> } }
cylinder { <3, 0, 4>, <3, 3, 4>, 0.5 pigment { color rgb <0.8, 0.2, 0.8> } }
