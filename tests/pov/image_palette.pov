// image_palette: image_map on a palette PNG (palette.png: 8x6, 4-bit, 6 entries, tRNS
// alphas 96 and 200 on entries 4 and 5) in front of a checkered wall. POV-Ray keeps the
// palette: `filter N, f` and `transmit N, t` set entry N (register (int)(N + 0.01)), `all`
// sets every entry (replacing the tRNS transmit rather than adding to it), and an entry
// without tRNS starts at filter 0, transmit 1 - alpha. Also interpolate 2 across entries,
// and the pre-3.7 rule that image colours are taken undecoded (#version 3.6 at parse time).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 50 }
light_source { <-3, 5, -8> rgb 1 }
plane { z, 2 pigment { checker rgb <1, 1, 1>, rgb <0.1, 0.1, 0.1> scale 0.5 } finish { ambient 0.3 } }
#declare Face = box { <0, 0, 0>, <1, 1, 0.01> }
object { Face
	pigment { image_map { png "palette.png" transmit 1, 0.7 filter 2, 0.5 filter 3.995, 0.8 } }
	finish { ambient 0.4 } scale <1.8, 1.35, 1> translate <-2, 0.1, 0> }
object { Face
	pigment { image_map { png "palette.png" transmit all 0.3 filter -1, 0.6 transmit 5 0.9 } }
	finish { ambient 0.4 } scale <1.8, 1.35, 1> translate <0.2, 0.1, 0> }
object { Face
	pigment { image_map { png "palette.png" interpolate 2 filter all 0.5 transmit 4, 0 } }
	finish { ambient 0.4 } scale <1.8, 1.35, 1> translate <-2, -1.5, 0> }
#version 3.6;
object { Face
	pigment { image_map { png "palette.png" transmit 0, 0.5 } }
	finish { ambient 0.4 } scale <1.8, 1.35, 1> translate <0.2, -1.5, 0> }
#version 3.7;
