// tiling 8, 9, 10, 11, 12, 15 and 18 on panels seen straight on (the x-z plane turned to face the camera), with a banded colour map, scales, rotations and a frequency.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
#declare M = color_map { [0 rgb <1, 0, 0>] [0.3333 rgb <1, 0.8, 0.8>] [0.3333 rgb <0, 0.6, 0>] [0.6666 rgb <0.8, 1, 0.8>] [0.6666 rgb <0, 0, 1>] [1 rgb <0.8, 0.8, 1>] }
#macro Panel(Col, Row, Pig)
  box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
    pigment { Pig }
    finish { ambient 1 diffuse 0 }
    translate <-3 + 2*Col, 2 - 2*Row, 0> }
#end
Panel(0, 0, pigment { tiling 8 color_map { M } scale 0.3 rotate -90*x })
Panel(1, 0, pigment { tiling 9 color_map { M } scale 0.25 rotate -90*x })
Panel(2, 0, pigment { tiling 10 color_map { M } scale 0.3 rotate -90*x })
Panel(3, 0, pigment { tiling 11 color_map { M } scale 0.2 rotate -90*x })
Panel(0, 1, pigment { tiling 12 color_map { M } scale 0.15 rotate -90*x })
Panel(1, 1, pigment { tiling 15 color_map { M } scale 0.2 rotate -90*x })
Panel(2, 1, pigment { tiling 8 color_map { M } scale 0.4 rotate <-90, 0, 20> translate <0.2, 0.1, 0> })
Panel(3, 1, pigment { tiling 9 color_map { M } scale 0.4 rotate <-90, 0, -30> })
Panel(0, 2, pigment { tiling 18 color_map { M } scale 0.25 rotate <-90, 0, 10> })
Panel(1, 2, pigment { tiling 11 color_map { M } frequency 2 scale 0.3 rotate <-90, 0, 45> })
Panel(2, 2, pigment { tiling 12 color_map { M } scale 0.3 rotate <-90, 0, 15> translate <-0.3, 0.2, 0> })
Panel(3, 2, pigment { tiling 15 color_map { M } scale 0.3 rotate <-90, 0, 60> })
