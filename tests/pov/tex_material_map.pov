// material_map on a palette PNG (palette.png: 8x6, 6 entries): textures chosen by palette index, fewer textures than entries (index above the count wraps, the count itself takes the last), once, map_type 1 on a sphere, and transforms after the block.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 50 }
light_source { <-3, 5, -8> rgb 1 }
#declare T1 = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { ambient 0.3 } }
#declare T2 = texture { pigment { checker rgb 1 rgb 0 scale 0.05 } finish { ambient 0.3 } }
#declare T3 = texture { pigment { rgb <0.1, 0.3, 0.9> } normal { bumps 0.6 scale 0.05 } finish { specular 0.6 } }
#declare T4 = texture { pigment { rgb <0.2, 0.8, 0.2> } finish { ambient 0.5 } }
box { <0, 0, 0>, <1, 1, 0.01>
  texture { material_map { png "palette.png" texture { T1 } texture { T2 } texture { T3 } texture { T4 } } }
  scale 2 translate <-2.3, -0.2, 0> }
box { <0, 0, 0>, <1, 1, 0.01>
  texture { material_map { png "palette.png" once texture { T4 } texture { T1 } texture { T3 } } scale 0.6 translate 0.2 }
  scale 2 translate <0.2, -0.2, 0> }
sphere { 0, 1
  texture { material_map { png "palette.png" map_type 1 texture { T3 } texture { T2 } texture { T1 } texture { T4 } texture { T2 } texture { T1 } } rotate 30*y }
  translate <1.1, -1.5, 0.5> }
