// rainbow_arcs: four rainbows over a checkered floor, a mirror ball and a solid glass ball.
// The first is cut to an arc of 150 degrees around a tilted up, faded from 70 degrees,
// and thinned by distance 40 (the near floor keeps most of its colour, the sky none); its
// colour map filters. The second gives falloff_angle alone (POV-Ray then keeps arc_angle
// at its raw default, 180 radians, so the fade barely starts); its colours transmit. The
// third is upside down and overlaps the first: where both colour a ray the two results
// are averaged. (A copy of a declared rainbow is left out: POV-Ray 3.7.0.10 frees the
// colour map it shares with the identifier before rendering, draws the band black and
// aborts at exit; docs/povray-behaviour.md.) The fourth has no colour map and does
// nothing. Rays inside the glass ball (not hollow) get no rainbow; reflected rays do.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -9> look_at <0, 2.5, 0> angle 90 }
background { rgb <0.25, 0.45, 0.8> }
light_source { <-10, 30, -20> rgb 1 }
plane { y, -1 pigment { checker rgb <0.9, 0.9, 0.8>, rgb <0.2, 0.5, 0.2> scale 2 } }
sphere { <-2.5, 0.5, 1>, 1.5 pigment { rgb 0.1 } finish { reflection 0.7 phong 0.6 } }
sphere { <2.8, 0.6, 0>, 1.4 pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { phong 0.8 }
  interior { ior 1.4 } }
rainbow {
  angle 24 width 10 distance 40
  direction <0.05, 0.12, 1> up <0.3, 1, 0>
  arc_angle 150 falloff_angle 70
  colour_map {
    [0.0 rgbf <1, 0.3, 1, 0.9>]
    [0.3 rgbf <0.2, 0.3, 1, 0.5>]
    [0.6 rgbf <0.2, 1, 0.3, 0.4>]
    [1.0 rgbf <1, 0.2, 0.1, 0.7>]
  }
}
rainbow {
  angle 11 width 5
  direction <0.05, 0.12, 1>
  falloff_angle 40
  color_map {
    [0.0 rgbt <1, 1, 0, 0.8>]
    [0.5 rgbft <0, 1, 1, 0.3, 0.2>]
    [1.0 rgbt <1, 0, 0, 0.5>]
  }
}
rainbow {
  angle 27.4 width 8 distance 30
  direction <0.05, 0.12, 1> up -y
  arc_angle 240 falloff_angle 120
  color_map { [0 rgb <1, 0.6, 0>] [0.5 rgbt <1, 1, 1, 0.6>] [1 rgb <0.5, 0, 1>] }
}
rainbow { angle 5 width 3 direction z }
