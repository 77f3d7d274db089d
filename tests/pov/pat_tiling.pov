// tiling 1 to 7 on panels seen straight on (the x-z plane turned to face the camera), with colour maps, scales, rotations, a wave type and turbulence.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
#declare M = color_map { [0 rgb <0.05, 0.05, 0.2>] [0.3 rgb <0.2, 0.6, 0.9>] [0.5 rgb <1, 1, 1>] [0.7 rgb <1, 0.9, 0.4>] [1 rgb <0.6, 0.05, 0.05>] }
#macro Panel(Col, Row, Pig)
  box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
    pigment { Pig }
    finish { ambient 1 diffuse 0 }
    translate <-3 + 2*Col, 2 - 2*Row, 0> }
#end
Panel(0, 0, pigment { tiling 1 color_map { M } scale 0.4 rotate -90*x })
Panel(1, 0, pigment { tiling 2 color_map { M } scale 0.3 rotate -90*x })
Panel(2, 0, pigment { tiling 3 color_map { M } scale 0.4 rotate -90*x })
Panel(3, 0, pigment { tiling 4 color_map { M } scale 0.4 rotate -90*x })
Panel(0, 1, pigment { tiling 6 color_map { M } scale 0.3 rotate -90*x })
Panel(1, 1, pigment { tiling 7 color_map { M } scale 0.3 rotate -90*x })
Panel(2, 1, pigment { tiling 5 color_map { M } scale 0.3 rotate <-90, 0, 25> })
Panel(3, 1, pigment { tiling 2 color_map { M } frequency 2 scale 0.5 rotate <-90, 0, 10> translate 0.3*x })
Panel(0, 2, pigment { tiling 3 color_map { M } sine_wave scale 0.5 rotate <-90, 0, -15> })
Panel(1, 2, pigment { tiling 4 color_map { M } turbulence 0.1 scale 0.5 rotate -90*x })
Panel(2, 2, pigment { tiling 6 color_map { M } scale 0.5 rotate <-90, 0, 30> translate <-0.2, 0.1, 0> })
Panel(3, 2, pigment { tiling 7 color_map { M } scale 0.6 rotate <-90, 0, 45> })
