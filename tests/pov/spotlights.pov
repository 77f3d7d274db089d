// spotlights.pov: a stage lit by three coloured spotlights whose pools overlap into white,
// so each object casts shadows of the complementary colours. The spots differ in radius,
// falloff and tightness; a fourth, narrow and hard-edged, picks out the back wall.
// Features: spotlight (point_at, radius, falloff, tightness), coloured shadows, ambient 0.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 3.2, -7>
  look_at <0, 1.0, 0>
  angle 54
}

background { rgb 0 }

light_source {
  <-3.5, 6, -3> rgb <1, 0.15, 0.1>
  spotlight point_at <-0.4, 0, 0.3> radius 14 falloff 24 tightness 0
}
light_source {
  <0, 6.5, -3.5> rgb <0.15, 1, 0.2>
  spotlight point_at <0, 0, 0.6> radius 10 falloff 28 tightness 10
}
light_source {
  <3.5, 6, -3> rgb <0.1, 0.25, 1>
  spotlight point_at <0.4, 0, 0.3> radius 20 falloff 22 tightness 30
}
light_source {
  <2, 1.0, -5> rgb 0.9
  spotlight point_at <-2.6, 2.2, 3.5> radius 4 falloff 6
}

#declare Matte = finish { ambient 0 diffuse 0.85 }

plane { y, 0 pigment { rgb 0.9 } finish { Matte } }
plane { z, 3.5 pigment { rgb 0.8 } finish { Matte } }

sphere { <-0.9, 0.75, 0.5>, 0.75 pigment { rgb 1 } finish { Matte } }
cylinder { <0.9, 0, 0.9>, <0.9, 2.2, 0.9>, 0.3 pigment { rgb 1 } finish { Matte } }
box {
  <-0.35, 0, -0.35>, <0.35, 0.7, 0.35>
  rotate y * 40
  translate <0.2, 0, -1.2>
  pigment { rgb 1 }
  finish { Matte }
}
