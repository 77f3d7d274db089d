// Declarations shared by decl.pov (tests/test_parse.c): every kind of scene value the
// grammar can declare.
#declare Ball = sphere { 0, 1 pigment { checker } }
#declare Lamp = light_source { <0, 10, 0>, rgb 1 }
#declare Red = pigment { rgb <1, 0, 0> }
#declare Shiny = finish { phong 0.9 phong_size 60 }
#declare Glassy = interior { ior 1.5 }
#declare Bottom = texture { pigment { Red } }
#declare Top = texture { pigment { rgbt <0, 0, 1, 0.5> } finish { Shiny } }
// a declaration right after a texture's must see the texture already declared
#declare Topped = sphere { 0, 1 texture { Top } }
#declare Up = transform { translate y }
#declare Cam = camera { location <0, 1, -4> look_at <0, 1, 0> }
