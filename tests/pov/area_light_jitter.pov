// area_light_jitter.pov: jittered area lights. POV-Ray draws its jitter from one random
// sequence per render thread, in render order; nimbus draws it from a hash of the point and
// grid position, so the grain of the penumbrae differs while their mean does not.
// psnr-min: 44 (jitter: measured 47.5 to 48.1 dB against povray with 1, 2 and 4 threads;
// povray's own 1- and 2-thread renders differ by 47.8 dB)
// Features: area_light with jitter, circular jitter, adaptive 1.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 4.5, -8>
  look_at <0, 0.8, 0>
  angle 52
}

background { color Black }

light_source {
  <-3, 6, -3> color rgb <1, 0.9, 0.8>
  area_light <3, 0, 0>, <0, 0, 3>, 6, 6
  adaptive 1 jitter
}
light_source {
  <3, 5, 1> color rgb <0.3, 0.45, 0.8>
  area_light <2, 0, 0>, <0, 2, 0>, 5, 5
  adaptive 1 jitter circular
}

#declare Matte = finish { ambient 0.02 diffuse 0.8 }

plane { y, 0 pigment { color White } finish { Matte } }
sphere { <-0.5, 0.9, 0.4>, 0.9 pigment { color rgb <1, 0.6, 0.5> } finish { Matte } }
box { <0.8, 0, -1.2>, <1.6, 1.5, -0.4> rotate -20*y pigment { color rgb <0.8, 0.9, 0.7> } finish { Matte } }
