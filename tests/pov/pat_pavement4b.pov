// pavement number_of_sides 4, more stones of 5 and 6 squares with rotations, a smooth colour map, frequency, turbulence and out-of-range corner values (POV-Ray takes interior and exterior modulo 3, form modulo 4).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
#declare M = color_map { [0 rgb <0.05, 0.05, 0.2>] [0.3 rgb <0.2, 0.6, 0.9>] [0.5 rgb <1, 1, 1>] [0.7 rgb <1, 0.9, 0.4>] [1 rgb <0.6, 0.05, 0.05>] }
#macro Panel(Col, Row, T, N, E, I, F, S, A)
  box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
    pigment { pavement number_of_sides 4 number_of_tiles T pattern N exterior E interior I form F
      color_map { M } scale S rotate <-90, 0, A> }
    finish { ambient 1 diffuse 0 }
    translate <-3 + 2*Col, 2 - 2*Row, 0> }
#end
Panel(0, 0, 5, 1, 2, 2, 2, 0.2, 20)
Panel(1, 0, 5, 6, 1, 1, 1, 0.15, -30)
Panel(2, 0, 5, 10, 0, 0, 0, 0.15, 45)
Panel(3, 0, 6, 3, 5, 4, 6, 0.12, 10)
Panel(0, 1, 6, 11, 2, 0, 2, 0.12, 0)
Panel(1, 1, 6, 14, 1, 2, 1, 0.12, 60)
Panel(2, 1, 6, 22, 0, 1, 2, 0.1, -15)
Panel(3, 1, 6, 33, 2, 2, 0, 0.1, 30)
Panel(0, 2, 4, 2, 2, 2, 2, 0.2, 0)
box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
  pigment { pavement number_of_sides 4 number_of_tiles 6 pattern 25 form 2 interior 2 exterior 2 color_map { M } frequency 2 scale 0.2 rotate -90*x }
  finish { ambient 1 diffuse 0 } translate <-1, -2, 0> }
box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
  pigment { pavement number_of_sides 4 number_of_tiles 5 pattern 11 color_map { M } turbulence 0.2 scale 0.2 rotate -90*x }
  finish { ambient 1 diffuse 0 } translate <1, -2, 0> }
box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
  pigment { pavement number_of_sides 4 number_of_tiles 6 pattern 20 interior 1 exterior 1 form 1 color_map { M } sine_wave scale 0.15 rotate <-90, 0, -40> }
  finish { ambient 1 diffuse 0 } translate <3, -2, 0> }
