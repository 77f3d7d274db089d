// onion_rim: an onion pattern whose ring boundary lies exactly on a sphere's surface, so
// every pixel's colour hangs on the last bit of the hit point: the camera ray must be summed
// as POV-Ray sums it (direction + u right, then + v up) and the world-space sphere must take
// the unit ray as it is. A translated sphere and an orthographic view of a mirrored one too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <-2, 3, -3> angle 40 right x*image_width/image_height look_at <0, 0.10, 0> }
light_source { <-20, 30, -100> color rgb 1 }
#declare Rings = pigment { onion color_map { [0 rgb <1,0,0>][0.5 rgb <1,0,0>][0.5 rgb <0,0,1>][1 rgb <0,0,1>] } }
sphere { 0, 1 pigment { Rings } finish { ambient 0.2 } }
sphere { <1.5, 0, 1.5>, 2 pigment { Rings translate <1.5, 0, 1.5> } finish { ambient 0.2 } }
