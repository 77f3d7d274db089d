// csg_disc_bbox: intersections with a disc. POV-Ray bounds an intersection by the
// intersection of its children's boxes, and a disc's box is its radius square 2e-3 thick,
// so a ray that never crosses that slab misses the whole object: the bowl (a sphere below
// a disc) is seen only where the ray has crossed the disc's square, and the glass dome
// (desk.pov's paperweight) loses its top edge.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -20> look_at <0, -1, 0> angle 50 }
light_source { <20, 100, -200> rgb 1 }
plane { y, -6 pigment { checker rgb 1, rgb 0.1 scale 2 } }
intersection {
	sphere { <0, 0, 0>, 4 }
	disc { 0, y, 5 }
	translate <-4.5, 0, 0>
	pigment { rgb <1, 0.4, 0.2> }
}
intersection {
	sphere { <0, -5, 0>, 10 }
	disc { 0, -y, 10.1 }
	scale 0.4 translate <4, -5.9999, -2>
	pigment { rgbf <0.8, 1, 0.95, 0.9> }
	finish { ambient 0.1 diffuse 0.1 reflection 0.1 phong 1 phong_size 400 }
	interior { ior 1.5 }
}
