// image_formats2: image maps under assumed_gamma 2.2 from Radiance HDR (run-length and
// flat scanlines; linear values, some above 1), OpenEXR (half, and float which POV-Ray
// reads as half), GIF (its palette decoded with the sRGB curve, a transparent entry, and
// `filter N` / `transmit N` per entry), JPEG (RGB and grey, sRGB), PPM (working-space
// values as they are, or decoded with `gamma 2.2`), a Targa (sRGB) transcoded into the
// working space; a bump_map of a Targa and an image_pattern of a PGM, read undecoded.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { orthographic location <2, 1.5, -1> look_at <2, 1.5, 0> right 4 * x up 3 * y }
background { rgb <0.2, 0.3, 0.4> }
light_source { <-3, 5, -8> rgb 1 }
#declare F = finish { ambient 1 diffuse 0 }
#macro Img(P, X, Y)
	box { <0, 0, -0.1>, <1, 1, 0> pigment { P } finish { F } scale 0.8 translate <X + 0.1, Y + 0.1, 0> }
#end
Img(pigment { image_map { hdr "fmt_rle.hdr" } }, 0, 2)
Img(pigment { image_map { "fmt_flat.hdr" } }, 1, 2)
Img(pigment { image_map { exr "fmt_half.exr" } }, 2, 2)
Img(pigment { image_map { exr "fmt_float.exr" } }, 3, 2)
Img(pigment { image_map { gif "fmt_pal.gif" } }, 0, 1)
Img(pigment { image_map { gif "fmt_pal.gif" filter 2, 0.7 transmit 9, 0.5 transmit 5, 0 } }, 1, 1)
Img(pigment { image_map { jpeg "fmt_rgb.jpg" } }, 2, 1)
Img(pigment { image_map { "fmt_grey.jpg" } }, 3, 1)
Img(pigment { image_map { ppm "fmt_p6.ppm" } }, 0, 0)
Img(pigment { image_map { ppm "fmt_p6.ppm" gamma 2.2 } }, 1, 0)
Img(pigment { image_map { tga "fmt_rgb24.tga" } }, 2, 0)
box { <0, 0, -0.1>, <1, 1, 0> pigment { image_pattern { pgm "fmt_p5.pgm" } color_map { [0 rgb <1, 0.2, 0>] [1 rgb <0, 0.4, 1>] } }
	normal { bump_map { tga "fmt_grey8.tga" bump_size 2 } } finish { ambient 0.3 diffuse 0.7 }
	scale 0.8 translate <3.1, 0.1, 0> }
