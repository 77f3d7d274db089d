// pavement number_of_sides 3 (polyiamonds) on panels seen straight on (the x-z plane turned to face the camera): 1 to 6 triangles per stone, each exterior, interior and form, the default number_of_sides, out-of-range corner values (taken modulo 3), rotations and a smooth colour map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
#declare M = color_map { [0 rgb 1] [0.2 rgb 1] [0.2 rgb 0] [0.6 rgb 0] [0.6 rgb <1, 0.6, 0.2>] [1 rgb <1, 0.6, 0.2>] }
#declare M2 = color_map { [0 rgb <0.05, 0.05, 0.2>] [0.3 rgb <0.2, 0.6, 0.9>] [0.5 rgb <1, 1, 1>] [0.7 rgb <1, 0.9, 0.4>] [1 rgb <0.6, 0.05, 0.05>] }
#macro Panel(Col, Row, T, N, E, I, F, S, A, C)
  box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
    pigment { pavement number_of_sides 3 number_of_tiles T pattern N exterior E interior I form F
      color_map { C } scale S rotate <-90, 0, A> }
    finish { ambient 1 diffuse 0 }
    translate <-3 + 2*Col, 2 - 2*Row, 0> }
#end
Panel(0, 0, 1, 1, 1, 1, 1, 0.3, 0, M)
Panel(1, 0, 2, 1, 2, 2, 2, 0.25, 0, M)
Panel(2, 0, 3, 1, 1, 0, 2, 0.25, 0, M)
Panel(3, 0, 4, 2, 2, 1, 1, 0.2, 15, M)
Panel(0, 1, 4, 3, 0, 2, 0, 0.2, 0, M2)
Panel(1, 1, 5, 1, 1, 2, 2, 0.15, 0, M)
Panel(2, 1, 5, 4, 2, 0, 1, 0.15, -32, M2)
Panel(3, 1, 6, 4, 0, 1, 2, 0.12, 0, M)
Panel(0, 2, 6, 7, 2, 2, 1, 0.12, 0, M)
Panel(1, 2, 6, 9, 1, 1, 0, 0.12, 45, M2)
Panel(2, 2, 6, 12, 5, 4, 3, 0.12, 0, M)
// the default: number_of_sides 3, one triangle per stone
box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
  pigment { pavement interior 2 color_map { M } scale 0.25 rotate -90*x }
  finish { ambient 1 diffuse 0 } translate <3, -2, 0> }
