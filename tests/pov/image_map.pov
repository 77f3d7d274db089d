// image_map: planar (repeated and once), spherical and cylindrical maps, interpolate 2 and 4,
// filter all and transmit all, with the include path's test.png.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 1, 0> angle 55 }
light_source { <-5, 10, -8> rgb 1 }
background { rgb <0.2, 0.25, 0.3> }
plane { y, 0 pigment { image_map { png "test.png" } rotate x * 90 scale 2 } }
box { <-3.5, 0.01, -1>, <-1.5, 2, -0.99> pigment { image_map { png "test.png" once interpolate 2 } scale 2 translate <-3.5, 0, 0> } }
sphere { <0, 1, 0.5>, 1 pigment { image_map { png "test.png" map_type 1 interpolate 4 } } }
cylinder { <2.5, 0.02, 0>, <2.5, 2, 0>, 0.8 pigment { image_map { png "test.png" map_type 2 transmit all 0.3 } scale <1, 2, 1> translate <2.5, 0, 0> } }
box { <-1, 0.01, -2.5>, <1, 0.8, -2.49> pigment { image_map { png "test.png" filter all 0.6 } scale 0.8 } }
