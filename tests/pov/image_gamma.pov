// image_gamma: image_map colours under assumed_gamma 2.2. POV-Ray 3.7 transcodes every
// image_map from the file's curve (sRGB for a PNG without gamma chunks, the power curve of
// a gAMA chunk, or `gamma g`) into the working space (linear^(1/2.2)); a palette PNG
// (palette.png) gets its palette transcoded, a grey PNG of 8 bits (hf_grey8.png) is
// stored as truncated 8-bit greys after that, an RGB PNG (hf_rgb8.png) and a gAMA 1/1.8
// PNG (img_gama18.png) are decoded per pixel. A bump_map of the grey file takes its
// values undecoded.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { orthographic location <1, 0.75, -1> look_at <1, 0.75, 0> right 2 * x up 1.5 * y }
light_source { <-3, 5, -8> rgb 1 }
#declare F = finish { ambient 1 diffuse 0 }
#declare Q = box { <0, 0, -0.1>, <1, 1, 0> }
object { Q pigment { image_map { png "palette.png" } } finish { F } scale <0.6, 0.7, 1> translate <0.05, 0.05, 0> }
object { Q pigment { image_map { png "hf_grey8.png" } } finish { F } scale <0.6, 0.7, 1> translate <0.7, 0.05, 0> }
object { Q pigment { image_map { png "hf_rgb8.png" interpolate 2 } } finish { F } scale <0.6, 0.7, 1> translate <1.35, 0.05, 0> }
object { Q pigment { image_map { png "img_gama18.png" } } finish { F } scale <0.6, 0.6, 1> translate <0.05, 0.85, 0> }
object { Q pigment { image_map { png "hf_grey8.png" gamma 1.6 } } finish { F } scale <0.6, 0.6, 1> translate <0.7, 0.85, 0> }
object { Q pigment { rgb <0.8, 0.6, 0.3> } normal { bump_map { png "hf_grey8.png" gamma 1.0 bump_size 3 } }
	finish { ambient 0.2 diffuse 0.8 } scale <0.6, 0.6, 1> translate <1.35, 0.85, 0> }
