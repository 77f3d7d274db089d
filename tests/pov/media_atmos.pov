// media_atmos: atmospheric media in a hollow bounding box, one light with media_attenuation
// and one without (only the first is dimmed on its way to the floor), a solid sphere that
// removes the atmosphere from its own volume.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -12> look_at <0, 1, 0> angle 50 }
media { scattering { 1, rgb 0.02 } absorption 0.03 samples 3 }
light_source { <-5, 8, -3> color rgb <1, 0.8, 0.6> media_attenuation on }
light_source { <6, 6, 4> color rgb <0.4, 0.5, 0.8> }
box { <-20, -1, -20>, <20, 20, 20> pigment { rgbt 1 } hollow }
sphere { <0, 1.5, 0>, 1.5 pigment { rgbf <0.9, 1, 0.9, 0.7> } finish { phong 0.5 } }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 scale 2 } }
plane { -z, -15 pigment { rgb <0.5, 0.6, 0.8> } finish { ambient 1 diffuse 0 } }
