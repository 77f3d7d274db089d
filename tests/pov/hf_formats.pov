// hf_formats: height fields from a Targa (24-bit: red high byte, green low byte), a
// colour-mapped Targa (index * 256), a PPM (8-bit colour as the Targa), a 16-bit PPM (its
// grey) and a PGM (its grey value), the 16x16 pictures of tests/data/io/make-formats.py.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2.5, 4, -4> look_at <2.5, 0, 1> angle 50 }
light_source { <-3, 8, -6> rgb 1 }
#declare T = texture { pigment { gradient y color_map { [0 rgb <0.2, 0.4, 1>] [1 rgb <1, 0.8, 0.3>] } } finish { ambient 0.2 diffuse 0.8 } }
#macro H(F, X, Z)
	object { F texture { T } translate <X, 0, Z> }
#end
H(height_field { tga "fmt_rgb24.tga" smooth }, 0, 0)
H(height_field { tga "fmt_cmap.tga" }, 2, 0)
H(height_field { "fmt_p6.ppm" }, 4, 0)
H(height_field { ppm "fmt_p6_16.ppm" smooth }, 1, 1.5)
H(height_field { pgm "fmt_p5.pgm" }, 3, 1.5)
