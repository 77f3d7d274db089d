// pavement number_of_sides 6 (polyhexes) on panels seen straight on (the x-z plane turned to face the camera): 1 to 5 hexagons per stone, each exterior, interior and form (exterior is ignored), out-of-range corner values (taken modulo 3), rotations and a smooth colour map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
#declare M = color_map { [0 rgb 1] [0.2 rgb 1] [0.2 rgb 0] [0.6 rgb 0] [0.6 rgb <1, 0.6, 0.2>] [1 rgb <1, 0.6, 0.2>] }
#declare M2 = color_map { [0 rgb <0.05, 0.05, 0.2>] [0.3 rgb <0.2, 0.6, 0.9>] [0.5 rgb <1, 1, 1>] [0.7 rgb <1, 0.9, 0.4>] [1 rgb <0.6, 0.05, 0.05>] }
#macro Panel(Col, Row, T, N, E, I, F, S, A, C)
  box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
    pigment { pavement number_of_sides 6 number_of_tiles T pattern N exterior E interior I form F
      color_map { C } scale S rotate <-90, 0, A> }
    finish { ambient 1 diffuse 0 }
    translate <-3 + 2*Col, 2 - 2*Row, 0> }
#end
Panel(0, 0, 1, 1, 0, 1, 1, 0.15, 0, M)
Panel(1, 0, 2, 1, 2, 2, 2, 0.12, 0, M)
Panel(2, 0, 3, 2, 1, 0, 2, 0.1, 0, M)
Panel(3, 0, 3, 3, 0, 1, 1, 0.1, 20, M2)
Panel(0, 1, 4, 1, 0, 2, 0, 0.08, 0, M)
Panel(1, 1, 4, 5, 1, 2, 2, 0.08, 0, M)
Panel(2, 1, 4, 7, 2, 0, 1, 0.08, -30, M2)
Panel(3, 1, 5, 2, 0, 1, 2, 0.07, 0, M)
Panel(0, 2, 5, 8, 2, 2, 1, 0.07, 0, M)
Panel(1, 2, 5, 13, 1, 1, 0, 0.07, 45, M2)
Panel(2, 2, 5, 19, 5, 4, 3, 0.07, 0, M)
Panel(3, 2, 5, 22, 0, 0, 2, 0.07, 0, M)
