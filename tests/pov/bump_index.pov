// bump_map use_index: on a palette image the heights are the palette indices (0 to 15 for
// the include path's 4-bit test.png), not the greyscale of the colours; use_color (the
// default) takes the greyscale. Plain, interpolate 2 and 4, and palette.png (8x6, 6 entries).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 50 }
light_source { <-5, 8, -10> rgb 1 }
#declare Face = box { <-1, -1, -0.01>, <1, 1, 0.01> pigment { rgb 1 } finish { phong 1 } }
object { Face normal { bump_map { png "test.png" bump_size 1 use_index } translate -(x+y)/2 scale 2 } translate <-2.2, 1.1, 0> }
object { Face normal { bump_map { png "test.png" bump_size 1 use_color } translate -(x+y)/2 scale 2 } translate <0, 1.1, 0> }
object { Face normal { bump_map { png "test.png" bump_size 0.3 use_index interpolate 2 } translate -(x+y)/2 scale 2 } translate <2.2, 1.1, 0> }
object { Face normal { bump_map { png "test.png" bump_size 0.3 use_index interpolate 4 } translate -(x+y)/2 scale 2 } translate <-2.2, -1.1, 0> }
object { Face normal { bump_map { png "palette.png" bump_size 0.5 use_index } translate -(x+y)/2 scale 2 } translate <0, -1.1, 0> }
object { Face normal { bump_map { png "palette.png" bump_size 2 use_index once interpolate 2 } translate -(x+y)/2 scale 1.5 } translate <2.2, -1.1, 0> }
