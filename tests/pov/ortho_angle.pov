// ortho_angle.pov: an orthographic view whose width is set by `angle` and the distance to
// look_at, looking down at a lamp-post's worth of quadric and quartic shapes: an
// edge-on torus solved with sturm, a cone whose point is at its base, an open tube, and a
// washer (disc with a hole) whose normal faces away from the camera.
// Features: orthographic camera with angle, torus sturm, cone with a zero base radius,
// open cylinder, disc with hole seen from its back, default checker colours.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  orthographic
  location <3, 4, -6>
  look_at <0, 0.6, 0>
  angle 40
}

background { rgb <0.3, 0.4, 0.6> }
light_source { <3, 5, -4> rgb 1 }
light_source { <-5, 2, -2> rgb 0.3 }

plane { y, 0 pigment { checker scale 0.8 } finish { ambient 0.2 } }

sphere { <0, 1, 0>, 1 pigment { rgb <0.8, 0.3, 0.2> } finish { phong 0.4 } }
cone { <2, 0.001, 0>, 0, <2, 1.5, 0>, 0.6 pigment { rgb <0.2, 0.3, 0.8> } }
cylinder {
  <-2, 1.5, 0>, <-2, 0.2, 0>, 0.5
  open
  pigment { rgb <0.2, 0.8, 0.8> }
  finish { specular 0.4 roughness 0.02 }
}
disc { <0, 2.5, 0>, <0, -1, 0.3>, 1, 0.5 pigment { rgb 1 } }
torus {
  0.7, 0.15
  sturm
  pigment { rgb <0.9, 0.8, 0.2> }
  rotate x * 90
  rotate y * 30
  translate <-0.4, 0.86, -1.9>
}
