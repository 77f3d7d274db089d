// transforms.pov: a spiral stair of boxes built in a #while loop, a sheared column made
// with `matrix`, a declared transform reused and undone with `inverse`, and the order rule
// for textures: transforms after a pigment move its pattern, those before do not.
// Features: translate, rotate, scale (uniform and not), matrix, transform{} (declared,
// nested, inverse), object{}, pigment checker with its own transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <1.5, 5.5, -8>
  look_at <0, 1.3, 0.5>
  angle 50
}

background { rgb <0.75, 0.8, 0.85> }
light_source { <-4, 12, -8> rgb 1 }
light_source { <8, 6, -2> rgb 0.3 shadowless }

plane { y, 0 pigment { rgb <0.6, 0.65, 0.55> } }

// spiral stair: each step is the same box, rotated a little further and raised
#declare Step = box { <0, -0.07, -0.22>, <1.3, 0.07, 0.22> }
#declare I = 0;
#while (I < 14)
  object {
    Step
    pigment { rgb <0.9, 0.55 + 0.03 * I, 0.2> }
    rotate y * (I * 25)
    translate <-2.4, 0.2 + I * 0.22, 1.8>
  }
  #declare I = I + 1;
#end
cylinder { <-2.4, 0, 1.8>, <-2.4, 3.4, 1.8>, 0.12 pigment { rgb 0.5 } }

// a column sheared by a matrix: x' = x + 0.4 y
cylinder {
  <0, 0, 0>, <0, 2.4, 0>, 0.35
  pigment { rgb <0.3, 0.55, 0.9> }
  matrix < 1,   0, 0,
           0.4, 1, 0,
           0,   0, 1,
           0,   0, 0 >
  translate <0.2, 0, 2.2>
}

// one declared transform, applied to two objects; the second is sent back by its inverse
#declare Lift = transform {
  scale <1.6, 0.6, 1>
  rotate z * 25
  translate <0.8, 1.4, 0.6>
}
sphere { <0, 0, 0>, 0.4 pigment { rgb <0.85, 0.2, 0.3> } transform Lift }
sphere {
  <2.6, 0.4, -1.4>, 0.4
  pigment { rgb <0.85, 0.2, 0.3> }
  transform { Lift }
  transform { Lift inverse }
}
#declare Twice = transform { transform Lift transform Lift }
sphere { <0, 0, 0>, 0.25 pigment { rgb <0.9, 0.9, 0.3> } transform Twice }

// order of texture and transform: the checker follows the scale written after it
box {
  <-0.5, 0, -0.5>, <0.5, 1, 0.5>
  scale <1.2, 1.2, 1.2>
  // 0.27, not 0.3: a checker edge exactly on a face would make the face's colour a coin toss
  pigment { checker rgb <0.2, 0.2, 0.25> rgb <0.95, 0.95, 0.9> scale 0.27 }
  rotate y * 30
  translate <0.2, 0, -1.4>
}
box {
  <-0.5, 0, -0.5>, <0.5, 1, 0.5>
  pigment { checker rgb <0.2, 0.2, 0.25> rgb <0.95, 0.95, 0.9> scale 0.3 }
  scale <1.2, 1.2, 1.2>
  rotate y * -20
  translate <2.4, 0, 1.0>
}

// a checkered ball whose pattern is rotated and squashed on its own
sphere {
  <0, 0, 0>, 0.6
  pigment {
    checker rgb <0.1, 0.5, 0.3> rgb <0.9, 0.85, 0.6>
    scale <0.25, 1.5, 0.25>
    rotate <30, 0, 20>
  }
  translate <-1.1, 0.6, -1.9>
}
