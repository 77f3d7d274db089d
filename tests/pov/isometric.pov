// isometric.pov: a stepped pyramid, an arch and a few props in an isometric view: an
// orthographic camera looking down the diagonal, whose right and up lengths set the
// size of the view, and a sky that keeps the world's y axis upright.
// Features: orthographic camera (location, look_at, right, up, sky), box, cylinder,
// difference, union, spotlight, torus, disc, ambient_light.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb 0.8 }

camera {
  orthographic
  location <10, 8.165, -10>
  sky <0, 1, 0>
  right x * 9.2
  up y * 6.9
  look_at <0, 0.5, 0>
}

background { rgb <0.95, 0.93, 0.88> }
light_source { <-6, 14, -9> rgb 0.9 }
light_source {
  <6, 6, 4> rgb <0.5, 0.6, 1.0>
  spotlight point_at <0, 0, 0> radius 25 falloff 40 tightness 2
}

// a square base
box { <-3.5, -0.2, -3.5>, <3.5, 0, 3.5> pigment { rgb <0.55, 0.75, 0.5> } }

// stepped pyramid
#declare S = 0;
#while (S < 4)
  box {
    <-1.6 + S * 0.4, S * 0.35, -1.6 + S * 0.4>, <1.6 - S * 0.4, (S + 1) * 0.35, 1.6 - S * 0.4>
    pigment { rgb <0.85, 0.75 - S * 0.08, 0.55 - S * 0.1> }
  }
  #declare S = S + 1;
#end

// an arch: a block minus a cylinder
difference {
  box { <-0.8, 0, -0.25>, <0.8, 1.3, 0.25> }
  cylinder { <0, 0.45, -1>, <0, 0.45, 1>, 0.45 }
  box { <-0.45, -0.1, -1>, <0.45, 0.45, 1> }
  pigment { rgb <0.8, 0.5, 0.45> }
  translate <-2.4, 0, 2.6>
}

// a well: a torus rim on a short tube with a dark disc of water inside
union {
  cylinder { <0, 0, 0>, <0, 0.45, 0>, 0.5 open }
  torus { 0.5, 0.08 translate <0, 0.45, 0> }
  disc { <0, 0.3, 0>, y, 0.5 pigment { rgb <0.1, 0.2, 0.45> } }
  pigment { rgb 0.7 }
  translate <2.4, 0, -2.4>
}

// trees: cones on trunks
#declare Tree = union {
  cylinder { <0, 0, 0>, <0, 0.4, 0>, 0.08 pigment { rgb <0.45, 0.3, 0.15> } }
  cone { <0, 0.3, 0>, 0.35, <0, 1.2, 0>, 0 pigment { rgb <0.2, 0.5, 0.25> } }
}
object { Tree translate <2.6, 0, 2.4> }
object { Tree scale 0.8 translate <1.9, 0, 2.9> }
object { Tree scale 1.2 translate <-2.7, 0, -1.8> }
