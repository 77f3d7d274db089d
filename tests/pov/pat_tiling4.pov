// The Penrose tilings 25 (pentagons, stars, boats, diamonds), 26 (kites and darts) and 27 (rhombs) on panels seen straight on: the centre, and far from it (deep deflations), with a six-band colour map, rotations, a scale and a sine wave.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
#declare M = color_map { [0 rgb <1, 0, 0>] [0.1666 rgb <1, 0.8, 0.8>] [0.1666 rgb <0, 0.6, 0>] [0.3333 rgb <0.8, 1, 0.8>] [0.3333 rgb <0, 0, 1>] [0.5 rgb <0.8, 0.8, 1>] [0.5 rgb <1, 1, 0>] [0.6666 rgb <0.2, 0.2, 0>] [0.6666 rgb <0, 1, 1>] [0.8333 rgb <0, 0.2, 0.2>] [0.8333 rgb <1, 0, 1>] [1 rgb <0.2, 0, 0.2>] }
#macro Panel(Col, Row, Pig)
  box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
    pigment { Pig }
    finish { ambient 1 diffuse 0 }
    translate <-3 + 2*Col, 2 - 2*Row, 0> }
#end
Panel(0, 0, pigment { tiling 25 color_map { M } scale 0.3 rotate -90*x })
Panel(1, 0, pigment { tiling 26 color_map { M } scale 0.4 rotate -90*x })
Panel(2, 0, pigment { tiling 27 color_map { M } scale 0.4 rotate -90*x })
Panel(3, 0, pigment { tiling 25 color_map { M } scale 0.1 rotate -90*x })
Panel(0, 1, pigment { tiling 26 color_map { M } translate <23.7, 0, -41.2> scale 0.25 rotate -90*x })
Panel(1, 1, pigment { tiling 27 color_map { M } translate <-57.3, 0, 12.9> scale 0.25 rotate <-90, 0, 20> })
Panel(2, 1, pigment { tiling 25 color_map { M } translate <150.2, 0, 77.7> scale 0.2 rotate -90*x })
Panel(3, 1, pigment { tiling 26 color_map { M } scale 0.12 rotate <-90, 0, 36> })
Panel(0, 2, pigment { tiling 27 color_map { M } sine_wave scale 0.15 rotate -90*x })
Panel(1, 2, pigment { tiling 25 color_map { M } translate <-3.1, 0, 2.4> scale 0.35 rotate <-90, 0, -12> })
Panel(2, 2, pigment { tiling 26 color_map { M } translate <1e3, 0, 2e3> scale 0.3 rotate -90*x })
Panel(3, 2, pigment { tiling 27 color_map { M } translate <-4e3, 0, 900> scale 0.3 rotate -90*x })
