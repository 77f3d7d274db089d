// open_shapes.pov: open and capped cylinders and cones, a disc with a hole, seen so that
// their inner surfaces show. A spotlight from above and a point light hung inside an open
// cone (a lampshade) that throws a ring of light on the floor.
// Features: cylinder, cylinder open, cone, cone open, disc with hole, spotlight (radius,
// falloff, tightness, point_at), point light, shadows, finish diffuse/ambient.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 4.2, -6.5>
  look_at <0, 0.9, 0.4>
  angle 55
}

background { rgb <0.08, 0.08, 0.10> }

light_source {
  <-3, 7, -4> rgb <1.0, 0.95, 0.85>
  spotlight
  point_at <0, 0, 0.5>
  radius 18
  falloff 32
  tightness 4
}

// the lamp inside the shade
light_source { <2.1, 1.45, 1.2> rgb <1.0, 0.8, 0.5> }

plane {
  y, 0
  pigment { rgb <0.7, 0.7, 0.68> }
  finish { ambient 0.05 diffuse 0.8 }
}

// a tube lying on its side: the open cylinder shows its inside
cylinder {
  <-2.2, 0.55, 1.2>, <-1.5, 0.55, -0.9>, 0.55
  open
  pigment { rgb <0.2, 0.6, 0.9> }
}
// the same tube with caps, behind it
cylinder {
  <-4.2, 0.45, 2.4>, <-3.0, 0.45, 0.9>, 0.45
  pigment { rgb <0.2, 0.6, 0.9> }
}

// lampshade: open cone around the lamp; its rim shadows make a ring on the floor
cone {
  <2.1, 0.9, 1.2>, 0.9, <2.1, 1.9, 1.2>, 0.45
  open
  pigment { rgb <0.95, 0.9, 0.75> }
  finish { ambient 0.15 diffuse 0.7 }
}
cylinder { <2.1, 1.9, 1.2>, <2.1, 3.5, 1.2>, 0.03 pigment { rgb 0.3 } }

// a funnel: an open cone tipped towards the camera
cone {
  <0.1, 1.0, -0.9>, 0.1, <0.2, 1.6, -1.5>, 0.55
  open
  pigment { rgb <0.85, 0.35, 0.25> }
}
cylinder { <0.1, 0, -0.9>, <0.1, 1.0, -0.9>, 0.05 pigment { rgb 0.4 } }

// a capped cone for comparison
cone {
  <-0.2, 0, 2.2>, 0.7, <-0.2, 1.5, 2.2>, 0.25
  pigment { rgb <0.85, 0.35, 0.25> }
}

// a washer: a disc with a hole, tilted
disc {
  <1.3, 0.75, -1.5>, <0.3, 1, -0.8>, 0.7, 0.35
  pigment { rgb <0.9, 0.8, 0.2> }
}
