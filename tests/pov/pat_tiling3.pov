// tiling 13, 14, 16, 17 and 19 to 24 on panels seen straight on (the x-z plane turned to face the camera), with a six-band colour map, scales, rotations and a frequency.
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
Panel(0, 0, pigment { tiling 13 color_map { M } scale 0.3 rotate -90*x })
Panel(1, 0, pigment { tiling 14 color_map { M } scale 0.3 rotate <-90, 0, 20> })
Panel(2, 0, pigment { tiling 16 color_map { M } scale 0.25 rotate -90*x })
Panel(3, 0, pigment { tiling 17 color_map { M } scale 0.25 rotate <-90, 0, -15> translate <0.2, 0.1, 0> })
Panel(0, 1, pigment { tiling 19 color_map { M } scale 0.25 rotate -90*x })
Panel(1, 1, pigment { tiling 20 color_map { M } scale 0.25 rotate <-90, 0, 30> })
Panel(2, 1, pigment { tiling 21 color_map { M } scale 0.3 rotate -90*x })
Panel(3, 1, pigment { tiling 22 color_map { M } scale 0.2 rotate <-90, 0, 10> })
Panel(0, 2, pigment { tiling 23 color_map { M } scale 0.2 rotate -90*x })
Panel(1, 2, pigment { tiling 24 color_map { M } scale 0.2 rotate <-90, 0, 45> })
Panel(2, 2, pigment { tiling 21 color_map { M } frequency 2 scale 0.4 rotate <-90, 0, 60> })
Panel(3, 2, pigment { tiling 16 color_map { M } scale 0.5 rotate <-90, 0, 5> translate <-0.3, 0.2, 0> })
