// image_formats: image maps from Targa (24-bit bottom-up, 32-bit top-down with alpha,
// 16-bit with its alpha bit, 8-bit grey, colour-mapped raw and RLE, RLE 24-bit whose runs
// cross row ends), PPM (binary, ASCII, 16-bit) and PGM (binary, ASCII with maxval 63)
// under assumed_gamma 1: Targa values are decoded with the sRGB curve, PPM and PGM values
// are taken as they are. 16x16 pictures of tests/data/io/make-formats.py.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2, 1.5, -1> look_at <2, 1.5, 0> right 4 * x up 3 * y }
background { rgb <0.2, 0.3, 0.4> }
#declare F = finish { ambient 1 diffuse 0 }
#macro Img(P, X, Y)
	box { <0, 0, -0.1>, <1, 1, 0> pigment { P } finish { F } scale 0.8 translate <X + 0.1, Y + 0.1, 0> }
#end
Img(pigment { image_map { tga "fmt_rgb24.tga" } }, 0, 2)
Img(pigment { image_map { tga "fmt_rgba32_top.tga" } }, 1, 2)
Img(pigment { image_map { "fmt_rgb16.tga" } }, 2, 2)
Img(pigment { image_map { tga "fmt_grey8.tga" } }, 3, 2)
Img(pigment { image_map { tga "fmt_cmap.tga" } }, 0, 1)
Img(pigment { image_map { tga "fmt_cmap_rle.tga" transmit 3, 0.6 filter 5, 0.8 } }, 1, 1)
Img(pigment { image_map { tga "fmt_rle24.tga" } }, 2, 1)
Img(pigment { image_map { ppm "fmt_p6.ppm" } }, 3, 1)
Img(pigment { image_map { ppm "fmt_p3.ppm" } }, 0, 0)
Img(pigment { image_map { ppm "fmt_p6_16.ppm" } }, 1, 0)
Img(pigment { image_map { pgm "fmt_p5.pgm" } }, 2, 0)
Img(pigment { image_map { "fmt_p2.pgm" interpolate 2 } }, 3, 0)
