// glass.pov: transparency and refraction in front of a checkered wall. A clear glass ball
// (ior 1.5) turns the wall upside down; a red filter slab throws a red shadow, a grey
// transmit pane a grey one; a water glass (ior 1.33) bends the rod standing in it; a
// hollow bubble and a tinted rgbft gem.
// Features: rgbf, rgbt, rgbft, filter and transmit transparency, interior { ior },
// refraction, hollow, shadows through transparent objects, reflection, phong.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera {
  location <0.4, 2.4, -6.5>
  look_at <0, 1.0, 0.5>
  angle 54
}

background { rgb <0.2, 0.2, 0.25> }
light_source { <-4, 8, -6> rgb 1 }
light_source { <5, 4, -5> rgb 0.25 shadowless }

plane {
  y, 0
  pigment { checker rgb <0.9, 0.9, 0.85> rgb <0.3, 0.35, 0.45> scale 0.6 }
}
plane {
  z, 3
  pigment { checker rgb <0.9, 0.85, 0.6> rgb <0.2, 0.45, 0.35> scale 0.5 }
  finish { ambient 0.15 }
}

// clear glass ball
sphere {
  <-1.6, 1.0, 0.2>, 0.9
  pigment { rgbf <0.98, 0.98, 0.98, 0.95> }
  finish { ambient 0 diffuse 0.05 phong 0.8 phong_size 120 reflection 0.06 }
  interior { ior 1.5 }
}

// red filter slab: its shadow is red
box {
  <-0.5, 0, -0.08>, <0.5, 1.6, 0.08>
  pigment { rgbf <1.0, 0.25, 0.2, 0.85> }
  finish { ambient 0 diffuse 0.1 phong 0.5 }
  rotate y * -25
  translate <0.6, 0, 1.4>
}

// grey transmit pane: its shadow is grey, it does not bend light (no interior)
box {
  <-0.5, 0, -0.05>, <0.5, 1.2, 0.05>
  pigment { rgbt <0.6, 0.7, 0.9, 0.6> }
  rotate y * 30
  translate <-0.3, 0, 2.2>
}

// a glass of water with a rod standing in it
#declare Water = interior { ior 1.33 }
cylinder {
  <1.9, 0.001, -0.4>, <1.9, 1.3, -0.4>, 0.45
  pigment { rgbf <0.85, 0.95, 1.0, 0.9> }
  finish { ambient 0 diffuse 0.05 phong 0.6 }
  interior { Water }
}
cylinder { <1.75, 0, -0.35>, <2.25, 2.0, -0.1>, 0.05 pigment { rgb <0.9, 0.5, 0.1> } }

// a hollow soap bubble and a tinted gem that both filters and transmits
sphere {
  <0.75, 0.55, -1.0>, 0.5
  hollow
  pigment { rgbt <0.9, 0.95, 1.0, 0.85> }
  finish { ambient 0 diffuse 0.1 phong 0.9 phong_size 200 reflection 0.1 }
}
intersection {
  box { <-0.4, -0.4, -0.4>, <0.4, 0.4, 0.4> rotate <45, 0, 0> rotate <0, 0, 35> }
  sphere { <0, 0, 0>, 0.5 }
  pigment { rgbft <0.3, 0.9, 0.5, 0.5, 0.3> }
  finish { phong 0.7 }
  interior { ior 1.8 }
  rotate y * 20
  translate <-0.35, 0.52, -2.2>
}
