// rainbow_alpha: rainbows with alpha output (+UA). A rainbow multiplies a ray's
// transmittance by k T (k its weight of the incoming colour, T its colour's transmit), so
// the sky behind a rainbow of opaque colours becomes opaque and a transmitting one stays
// partly clear; a nearby transmitting ball keeps most of its own alpha (k near 1). The
// two bands overlap on one side, where their colours are averaged.
// povray-options: +UA
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 80 }
background { rgbt <0.1, 0.2, 0.5, 0.7> }
light_source { <-10, 20, -15> rgb 1 }
sphere { <0.8, -0.3, 0>, 1 pigment { rgbt <1, 0.4, 0.2, 0.5> } finish { phong 0.5 } }
rainbow {
  angle 20 width 8 distance 100 direction <0.1, 0, 1>
  color_map { [0 rgbt <1, 0, 0, 0.9>] [0.5 rgbt <0, 1, 0, 0.2>] [1 rgbft <0, 0, 1, 0.4, 0.5>] }
}
rainbow {
  angle 26 width 8 distance 50 direction <-0.2, 0.1, 1> up <1, 1, 0> arc_angle 270
  color_map { [0 rgb <1, 1, 0>] [1 rgbf <1, 0, 1, 0.6>] }
}
