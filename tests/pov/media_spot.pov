// media_spot: spotlight beams in atmospheric haze (lit and unlit intervals, ratio), a sphere
// casting its shadow through the beams. Atmospheric media inside a hollow room.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <6, 4, -12> look_at <0, 2.5, 0> angle 50 }
media { scattering { 1, rgb 0.04 } intervals 3 samples 4 ratio 0.8 }
light_source { <-4, 8, -2> color rgb <1, 0.4, 0.3> * 2 spotlight point_at <0, 0, 0>
  radius 8 falloff 14 tightness 2 media_attenuation on }
light_source { <4, 8, -2> color rgb <0.3, 0.5, 1> * 2 spotlight point_at <0.5, 0, 1>
  radius 6 falloff 12 }
light_source { <0, 9, -9> color rgb 0.3 shadowless }
box { <-10, 0, -14>, <10, 10, 10> pigment { rgb 0.8 } finish { ambient 0.05 diffuse 0.7 } hollow }
sphere { <0, 3, 0>, 1 pigment { rgb <1, 0.9, 0.6> } finish { phong 0.6 } }
