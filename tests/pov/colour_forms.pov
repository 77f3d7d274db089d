// colour_forms.pov: the same kinds of scene data written in POV-Ray's other spellings:
// colour keywords component by component, filter and transmit after rgb, a checker made of
// two pigment blocks, an inside-out box, `hollow off`, a light with fade_power 3, and a
// camera moved by its own rotate and translate with a negative right vector (a mirror
// image: the scene comes out flipped left to right).
// Features: color/colour, red/green/blue, filter/transmit keywords, checker with pigment
// blocks, inverse, hollow off, fade_power, camera transforms, negative right.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light 0.6 }

camera {
  location <0, 1.6, -5>
  up y
  right -x * 4/3
  direction z * 1.6
  look_at <0, 0.8, 0>
  rotate y * -12
  translate <0.4, 0, 0>
}

background { color red 0.2 green 0.3 blue 0.5 }
light_source { <2.5, 3, -2.5> color rgb 1.6 fade_distance 2.5 fade_power 3 }
light_source { <-3, 5, -4> colour rgb <0.35, 0.35, 0.8> shadowless }

plane {
  y, 0
  pigment {
    checker pigment { color rgb <1, 0.95, 0.6> } pigment { colour rgb 0.2 }
    scale 0.7
    rotate y * 30
  }
}

sphere {
  <0, 1, 0.3>, 1
  pigment { color rgb <1, 1, 1> filter 0.6 transmit 0.2 }
  finish { phong 0.7 }
  interior { ior 1.2 }
}
sphere {
  <-1.9, 0.6, 0.8>, 0.6
  pigment { color rgbt <0.2, 0.8, 0.2, 0.5> }
  hollow off
}
box {
  <1.1, 0.001, -1.2>, <2.1, 1, -0.2>
  pigment { color red 0.9 green 0.4 blue 0.2 }
  finish { ambient rgb <0.3, 0, 0> diffuse 0.5 brilliance 0.3 }
  inverse
}
// an arrow pointing to +x, so the mirror flip is visible
union {
  cylinder { <-0.6, 0, 0>, <0.3, 0, 0>, 0.08 }
  cone { <0.3, 0, 0>, 0.2, <0.7, 0, 0>, 0 }
  pigment { color rgb <0.9, 0.9, 0.95> }
  translate <-0.3, 0.09, -1.7>
}
