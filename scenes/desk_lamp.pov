// desk_lamp.pov: a desk at night, lit only by an angled lamp. Inside its open cone shade
// a spotlight throws a pool of light on a book, a mug and an apple; a faint bulb glow
// fades with distance; the dark room gets a little bounce light from a shadowless fill.
// Uses open cone, spotlight, fade_distance/fade_power, difference, union, torus, matrix.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.5, 0.55, 0.7> }

camera {
  location <-0.6, 2.4, -4.6>
  look_at <0.2, 0.9, 0.3>
  angle 48
}

background { color rgb <0.02, 0.02, 0.03> }

// the lamp's head: everything below is placed in its frame, the bulb at the origin
#declare Tilt = <0, -20, -25>;
#declare Pivot = <1.0, 2.05, 0.9>;
#declare Head = transform { rotate z * Tilt.z rotate y * Tilt.y translate Pivot }
// where the arm meets the top of the shade, in world space
#declare Top = vrotate(vrotate(<0, 0.42, 0>, z * Tilt.z), y * Tilt.y) + Pivot;

light_source {
  <0, 0, 0> color rgb <1.0, 0.85, 0.6> * 1.6
  spotlight point_at <0, -1, 0> radius 28 falloff 42 tightness 3
  transform Head
}
light_source {
  <0, -0.05, 0> color rgb <1.0, 0.8, 0.5> * 0.5
  fade_distance 0.6 fade_power 2
  transform Head
}
light_source { <-3, 4, -6> color rgb <0.1, 0.11, 0.16> shadowless }

// the desk top and a wall behind it
box {
  <-2.6, -0.1, -1.4>, <2.6, 0, 1.6>
  pigment { color rgb <0.42, 0.24, 0.12> }
  finish { ambient 0.03 diffuse 0.7 specular 0.3 roughness 0.03 reflection 0.04 }
}
plane { z, 1.6 pigment { color rgb <0.55, 0.6, 0.55> } finish { ambient 0.05 diffuse 0.7 } }
plane { y, -1.2 pigment { color rgb 0.15 } }

// the lamp: base, two arms and the shade with its bulb
#declare Metal = texture {
  pigment { color rgb <0.15, 0.3, 0.25> }
  finish { ambient 0.05 diffuse 0.5 phong 0.7 phong_size 60 reflection 0.1 }
}
union {
  cylinder { <1.9, 0, 1.1>, <1.9, 0.08, 1.1>, 0.35 }
  cylinder { <1.9, 0.08, 1.1>, <1.6, 1.3, 1.25>, 0.035 }
  sphere { <1.6, 1.3, 1.25>, 0.06 }
  cylinder { <1.6, 1.3, 1.25>, Top, 0.035 }
  texture { Metal }
}
cone {
  <0, -0.02, 0>, 0.42, <0, 0.42, 0>, 0.14
  open
  texture { Metal }
  transform Head
}
sphere {
  <0, 0.06, 0>, 0.09
  pigment { color rgb <1.0, 0.95, 0.8> }
  finish { ambient 1 diffuse 0 }
  no_shadow
  transform Head
}

// a book: covers and pages, slightly turned
union {
  box { <-0.6, 0, -0.42>, <0.6, 0.03, 0.42> pigment { color rgb <0.6, 0.08, 0.08> } }
  box { <-0.58, 0.03, -0.4>, <0.56, 0.17, 0.4> pigment { color rgb <0.92, 0.9, 0.82> } }
  box { <-0.6, 0.17, -0.42>, <0.6, 0.2, 0.42> pigment { color rgb <0.6, 0.08, 0.08> } }
  rotate y * 12
  translate <0.25, 0.001, 0.0>
}

// a mug: a cylinder hollowed by another, with a torus handle
union {
  difference {
    cylinder { <0, 0, 0>, <0, 0.5, 0>, 0.22 }
    cylinder { <0, 0.04, 0>, <0, 0.6, 0>, 0.19 }
  }
  torus { 0.12, 0.03 rotate x * 90 translate <0.25, 0.26, 0> }
  pigment { color rgb <0.85, 0.85, 0.9> }
  finish { phong 0.6 phong_size 80 }
  rotate y * -130
  translate <-0.9, 0.001, 0.35>
}

// an apple, squashed a little by a matrix
union {
  sphere { <0, 0, 0>, 0.2 }
  cylinder { <0, 0.15, 0>, <0.02, 0.28, 0>, 0.012 pigment { color rgb <0.3, 0.2, 0.1> } }
  pigment { color rgb <0.55, 0.75, 0.15> }
  finish { phong 0.5 phong_size 40 }
  matrix < 1.05, 0,    0,
           0,    0.92, 0,
           0,    0,    1.05,
           0,    0.185, 0 >
  translate <0.85, 0.2, -0.55>
}
