// media_shadow: the shadow of an object in scattering media: shadow rays from every sample
// through the container wall (attenuated on the way by the contained medium).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -10> look_at <0, 1.5, 0> angle 45 }
light_source { <2, 9, 2> color rgb 1.2 }
box { <-3, 0.01, -3>, <3, 4, 3> pigment { rgbt 1 } hollow
  interior { media { scattering { 5, rgb <0.2, 0.22, 0.25> eccentricity 0.4 } samples 6 } } }
sphere { <0, 2.5, 0>, 0.8 pigment { rgb <0.9, 0.3, 0.2> } }
plane { y, 0 pigment { rgb 0.7 } }
