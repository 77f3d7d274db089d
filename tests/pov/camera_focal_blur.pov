// Focal blur: 19 lens samples (POV-Ray's 19-point hexagonal grid) with the focus on the
// middle sphere; near and far spheres and the checker blur. Sampling stops early by
// POV-Ray's confidence test.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera {
  location <0, 2, -8>
  look_at <0, 1, 0>
  angle 45
  aperture 0.6
  blur_samples 19
  focal_point <0, 1, 0>
}
light_source { <-10, 20, -15> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } }
sphere { <-2.2, 1, -3>, 1 pigment { color rgb <1, 0.3, 0.2> } finish { phong 0.8 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.2, 0.8, 0.3> } finish { phong 0.8 } }
sphere { <2.5, 1.5, 6>, 1.5 pigment { color rgb <0.2, 0.4, 1> } finish { phong 0.8 } }
background { color rgb <0.5, 0.6, 0.8> }
