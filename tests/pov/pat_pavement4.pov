// pavement number_of_sides 4 on panels seen straight on (the x-z plane turned to face the camera): 1 to 6 squares per stone, each exterior, interior and form, the templates' colour map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
#declare M = color_map { [0 rgb 1] [0.2 rgb 1] [0.2 rgb 0] [0.6 rgb 0] [0.6 rgb <1, 0.6, 0.2>] [1 rgb <1, 0.6, 0.2>] }
#macro Panel(Col, Row, T, N, E, I, F, S)
  box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
    pigment { pavement number_of_sides 4 number_of_tiles T pattern N exterior E interior I form F
      color_map { M } scale S rotate -90*x }
    finish { ambient 1 diffuse 0 }
    translate <-3 + 2*Col, 2 - 2*Row, 0> }
#end
Panel(0, 0, 1, 1, 0, 0, 0, 0.3)
Panel(1, 0, 2, 1, 1, 1, 1, 0.25)
Panel(2, 0, 3, 2, 2, 2, 2, 0.25)
Panel(3, 0, 4, 3, 0, 1, 2, 0.2)
Panel(0, 1, 4, 5, 2, 0, 1, 0.2)
Panel(1, 1, 5, 3, 1, 2, 0, 0.15)
Panel(2, 1, 5, 8, 2, 1, 3, 0.15)
Panel(3, 1, 5, 12, 0, 2, 2, 0.15)
Panel(0, 2, 6, 7, 2, 2, 1, 0.12)
Panel(1, 2, 6, 17, 1, 0, 2, 0.12)
Panel(2, 2, 6, 29, 2, 1, 0, 0.12)
Panel(3, 2, 6, 35, 1, 2, 2, 0.12)
