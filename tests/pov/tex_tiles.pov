// texture { tiles { ... tile2 ... } }: POV-Ray's old checker texture, with a layered first tile, patterned tiles, transforms after the block, and a declared tiles texture transformed again.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> angle 60 }
light_source { <-5, 8, -10> rgb 1 }
plane { y, -1
  texture { tiles {
      texture { pigment { rgb <0.9, 0.8, 0.6> } finish { ambient 0.2 diffuse 0.7 } }
      texture { pigment { gradient x color_map { [0 rgbt <0, 0, 0.5, 0.5>] [1 rgbt 1] } } }
      tile2
      texture { pigment { wood color_map { [0 rgb <0.5, 0.25, 0.1>] [1 rgb <0.8, 0.5, 0.2>] } scale 0.2 } finish { ambient 0.2 diffuse 0.7 } }
    } scale 1.5 rotate 20*y } }
#declare T = texture { tiles {
    texture { pigment { checker rgb 1 rgb <1, 0, 0> scale 0.1 } }
    tile2
    texture { pigment { rgb <0.1, 0.3, 0.9> } normal { bumps 0.5 scale 0.1 } finish { specular 0.5 } }
  } scale 0.5 }
sphere { <-1.5, 0.2, 0>, 1.1 texture { T } }
box { <0.4, -1, -1>, <2.4, 1, 1> texture { T rotate 45*y } }
