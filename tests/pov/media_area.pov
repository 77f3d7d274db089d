// media_area: an area light (3 x 3 grid, no jitter) lighting scattering media: visibility
// averaged over the grid, attenuation from the light's centre; a slab casts a soft shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -9> look_at <0, 1.5, 0> angle 45 }
light_source { <0, 7, 0> color rgb 1.3 area_light <3, 0, 0>, <0, 0, 3>, 3, 3 adaptive 1 }
box { <-3, 0.01, -2>, <3, 4, 2> pigment { rgbt 1 } hollow
  interior { media { scattering { 1, rgb 0.12 } samples 4 } } }
box { <-1, 3, -1>, <1, 3.2, 1> pigment { rgb 0.4 } }
plane { y, 0 pigment { rgb 0.8 } }
