// The block patterns square, triangular and cubic on panels seen straight on: default colours, partial and full colour lists, pigment and texture lists, turbulence and transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y }
light_source { <-5, 8, -10> rgb 1 }
#macro Panel(Col, Row, Tex)
  box { <-0.98, -0.98, 0>, <0.98, 0.98, 0.1>
    texture { Tex }
    translate <-3 + 2*Col, 2 - 2*Row, 0> }
#end
#declare F = finish { ambient 1 diffuse 0 }
Panel(0, 0, texture { pigment { square scale 0.3 rotate -90*x } finish { F } })
Panel(1, 0, texture { pigment { square rgb 1, rgb <0.8, 0.4, 0> scale 0.25 rotate <-90, 0, 20> } finish { F } })
Panel(2, 0, texture { pigment { triangular scale 0.3 rotate -90*x } finish { F } })
Panel(3, 0, texture { pigment { triangular rgb 0.1, rgb 0.3, rgb 0.5, rgb 0.7, rgb 0.9, rgb <1, 0.5, 0> scale 0.37 rotate <-90, 0, 10> translate <0.1, 0.2, 0> } finish { F } })
Panel(0, 1, texture { pigment { cubic scale 0.5 } finish { F } })
Panel(1, 1, texture { pigment { cubic rotate <30, 40, 0> translate <0, 0, 0.3> } finish { F } })
Panel(2, 1, texture { pigment { cubic rgb 0, rgb 0.2, rgb 0.4, rgb 0.6, rgb 0.8, rgb 1 rotate <10, 20, 30> translate <0.2, -0.1, 0.5> } finish { F } })
Panel(3, 1, texture { pigment { square pigment { rgb <1, 0, 0> } pigment { bozo scale 0.1 } pigment { rgb 1 } pigment { checker rgb 0 rgb 1 scale 0.05 } scale 0.5 rotate -90*x } finish { F } })
Panel(0, 2, texture { pigment { triangular turbulence 0.2 scale 0.3 rotate -90*x } finish { F } })
Panel(1, 2, texture { square texture { pigment { rgb <0.9, 0.2, 0.1> } finish { F } } texture { pigment { rgb <0.1, 0.8, 0.2> } finish { F } }
  texture { pigment { rgb <0.1, 0.2, 0.9> } finish { F } } texture { pigment { rgb 0.8 } finish { ambient 0.2 diffuse 0.8 } } scale 0.4 rotate -90*x })
Panel(2, 2, texture { pigment { rgb 0.7 } normal { square 0.8 scale 0.3 rotate -90*x } finish { ambient 0.1 diffuse 0.9 } })
Panel(3, 2, texture { pigment { rgb 0.7 } normal { cubic normal { bumps 0.5 scale 0.05 } normal { dents 0.5 scale 0.1 } normal { granite 0.3 } normal { agate 0.3 } normal { waves 0.5 } normal { ripples 0.5 } rotate <20, 30, 0> scale 0.5 } finish { ambient 0.1 diffuse 0.9 } })
