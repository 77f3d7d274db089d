// mirrors.pov: a corridor between two facing mirrors. Looking into one mirror shows a
// receding line of copies of the room that ends, after max_trace_level bounces, in black.
// A chrome ball, a gold ball (coloured reflection) and a softly reflecting floor.
// Features: finish reflection (float and colour), global_settings max_trace_level,
// checker, phong, specular, shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 7 }

camera {
  location <1.6, 1.5, -3.4>
  look_at <-2.2, 1.0, -0.6>
  angle 60
}

background { rgb <0.4, 0.55, 0.75> }
light_source { <0, 6, -3> rgb 1 }
light_source { <1, 2.5, 4> rgb 0.3 }

plane {
  y, 0
  texture {
    pigment { checker rgb <0.8, 0.78, 0.7> rgb <0.15, 0.2, 0.3> scale 0.8 }
    finish { diffuse 0.75 reflection 0.12 }
  }
}

// the two mirrors, facing each other across the corridor, in wooden frames; the right one
// is the left one mirrored by a negative scale
#declare Mirror = texture {
  pigment { rgb 0.02 }
  finish { ambient 0 diffuse 0.05 reflection 0.92 }
}
#declare Wood = texture { pigment { rgb <0.45, 0.25, 0.12> } finish { phong 0.3 } }
#declare Panel = union {
  box { <-0.1, 0.3, -4>, <0, 2.5, 4> texture { Mirror } }
  box { <-0.3, 0.1, -4.2>, <-0.1, 2.7, 4.2> texture { Wood } }
}
object { Panel translate <-2.2, 0, 0> }
object { Panel scale <-1, 1, 1> translate <2.2, 0, 0> }

sphere {
  <-0.6, 0.7, 1.2>, 0.7
  texture {
    pigment { rgb 0 }
    finish { ambient 0 diffuse 0 reflection 0.95 specular 0.8 roughness 0.01 }
  }
}
sphere {
  <0.9, 0.55, 0.1>, 0.55
  texture {
    pigment { rgb <0.3, 0.2, 0.05> }
    finish { ambient 0.05 diffuse 0.3 reflection rgb <0.9, 0.7, 0.3> phong 0.6 phong_size 80 }
  }
}
box {
  <-0.35, 0, -0.35>, <0.35, 0.7, 0.35>
  rotate y * 35
  translate <0.3, 0, 2.8>
  pigment { rgb <0.8, 0.15, 0.15> }
}
cone { <-0.9, 0, -1.0>, 0.3, <-0.9, 0.9, -1.0>, 0 pigment { rgb <0.2, 0.7, 0.3> } }
