// Fractal patterns on panels seen straight on: magnet 1 and 2 in mandel and julia forms, mandel and julia with exponents 3, 4, 6 and 33, every interior and exterior type.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
#declare M = color_map { [0 rgb <0.05, 0.05, 0.2>] [0.3 rgb <0.2, 0.6, 0.9>] [0.7 rgb <1, 0.9, 0.4>] [1 rgb <0.6, 0.05, 0.05>] }
#macro Panel(Col, Row, Pig)
  box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
    pigment { Pig }
    finish { ambient 1 diffuse 0 }
    translate <-3 + 2*Col, 2 - 2*Row, 0> }
#end
Panel(0, 0, pigment { magnet 1 mandel 30 color_map { M } scale 0.5 translate <0.5, 0, 0> })
Panel(1, 0, pigment { magnet 2 mandel 30 interior 1, 0.5 color_map { M } scale 0.4 translate <0.6, 0, 0> })
Panel(2, 0, pigment { magnet 1 julia <0.5, 0.3>, 30 exterior 2, 0.3 interior 2, 0.5 color_map { M } scale 0.8 })
Panel(3, 0, pigment { magnet 2 julia <1.2, 0.1>, 30 exterior 3, 0.4 interior 3, 0.5 color_map { M } scale 0.8 })
Panel(0, 1, pigment { mandel 30 exponent 3 exterior 4, 0.2 interior 4, 1 color_map { M } scale 0.9 })
Panel(1, 1, pigment { mandel 30 exponent 4 exterior 5, 0.2 interior 5, 1 color_map { M } scale 0.9 })
Panel(2, 1, pigment { mandel 30 exponent 6 exterior 6, 0.2 interior 6, 0.5 color_map { M } scale 0.9 })
Panel(3, 1, pigment { mandel 20 exponent 33 exterior 7, 5 interior 1, 1 color_map { M } scale 0.9 })
Panel(0, 2, pigment { julia <-0.5, 0.5>, 30 exponent 5 exterior 8, 4 color_map { M } scale 0.8 })
Panel(1, 2, pigment { julia <0.3, 0.5>, 30 exponent 3 exterior 0, 0.5 interior 1, 1 color_map { M } scale 0.8 })
Panel(2, 2, pigment { magnet 1 mandel 40 exterior 7, 6 interior 6, 2 scale 0.5 translate <0.6, 0, 0> })
Panel(3, 2, pigment { magnet 2 mandel 40 exterior 8, 3 interior 4, 0.5 scale 0.4 translate <0.6, 0, 0> })
