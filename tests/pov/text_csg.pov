// text: a string cut out of a box (difference) and text with a pattern texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 1.2, -4> look_at <1.5, 0.3, 0> angle 62 }
light_source { <-3, 6, -6> color rgb 1 }
light_source { <5, 3, -2> color rgb 0.3 }
background { color rgb <0.15, 0.15, 0.2> }
difference {
  box { <-0.2, -0.3, 0>, <3.6, 0.9, 0.4> }
  text { ttf "timrom.ttf" "NIMBUS" 0.6, 0 scale <0.95, 1, 1> translate <-0.05, -0.1, -0.1> }
  pigment { color rgb <0.9, 0.85, 0.7> }
  rotate <-30, 0, 0> translate <0, 0.3, 0>
}
text { ttf "cyrvetic" "Wood & Marble" 0.2, <0.02, 0, 0>
  texture { pigment { marble turbulence 0.6 color_map { [0 rgb <0.2, 0.1, 0.05>] [1 rgb <1, 0.8, 0.5>] } scale 0.3 }
            finish { phong 0.6 } }
  scale 0.4 rotate <0, 10, 0> translate <0, -0.8, -0.5> }
intersection {
  text { ttf "crystal.ttf" "ab" 1, 0 }
  sphere { <0.5, 0.3, 0.5>, 0.55 }
  pigment { granite scale 0.5 } scale 0.6 translate <2.7, -0.75, -1> }
plane { y, -1 pigment { color rgb 0.6 } }
