// primitives.pov: every basic shape of issue 2 on a checkered floor, lit by one point
// light and a dim fill light. Features: sphere, box, cylinder, cone, torus, disc, plane,
// checker pigment, perspective camera with location/look_at/angle, background, shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0.3, 3.2, -7.5>
  look_at <0, 0.7, 0>
  angle 52
}

background { rgb <0.55, 0.65, 0.80> }

light_source { <-6, 9, -7> rgb 1 }
light_source { <7, 4, -3> rgb 0.25 }

plane {
  y, 0
  pigment { checker rgb <0.85, 0.85, 0.80> rgb <0.25, 0.30, 0.35> }
}

// back row
sphere {
  <-2.6, 0.9, 1.6>, 0.9
  pigment { rgb <0.85, 0.20, 0.15> }
}
box {
  <-0.75, 0, 0.85>, <0.75, 1.5, 2.35>
  pigment { rgb <0.20, 0.55, 0.85> }
  rotate y*28
}
cylinder {
  <2.55, 0, 1.7>, <2.55, 1.8, 1.7>, 0.65
  pigment { rgb <0.95, 0.75, 0.20> }
}

// front row
cone {
  <-1.7, 0, -1.1>, 0.7, <-1.7, 1.6, -1.1>, 0.05
  pigment { rgb <0.30, 0.75, 0.35> }
}
torus {
  0.62, 0.23
  pigment { rgb <0.75, 0.35, 0.80> }
  rotate x*-35
  translate <0.3, 0.75, -1.6>
}
disc {
  <1.85, 0.6, -1.3>, <-0.5, 1.0, -0.9>, 0.6
  pigment { rgb <0.95, 0.95, 0.95> }
}
