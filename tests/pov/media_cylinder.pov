// media_cylinder: a cylinder light's beam through a scattering container (its lit range
// starts behind the light at 0, as POV-Ray's does), a post in the beam.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -9> look_at <0, 1.5, 0> angle 55 }
light_source { <-6, 3, 0> color rgb <1, 0.9, 0.7> * 1.5 cylinder point_at <6, 1, 0>
  radius 0.6 falloff 1.2 tightness 1 }
light_source { <0, 6, -8> color rgb 0.5 media_interaction off }
box { <-5, 0, -3>, <5, 4, 3> pigment { rgbt 1 } hollow
  interior { media { scattering { 4, rgb 0.12 } absorption 0.02 intervals 2 samples 5 } } }
cylinder { <0, 0, 0>, <0, 3.5, 0>, 0.3 pigment { rgb <0.6, 0.8, 0.6> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
