// inside_glass.pov: the camera sits inside a large, faintly tinted glass marble and looks
// out at a small world: everything is seen through one refracting surface, and a
// diamond-like ball (ior 2.4) traps rays by total internal reflection until the low
// max_trace_level ends them.
// Features: camera inside a refracting object, interior ior, rgbf, rgbft, total internal
// reflection, max_trace_level, reflection, checker.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 4 }

camera {
  location <0, 1.1, -2.2>
  look_at <0.2, 0.9, 2>
  angle 75
}

background { rgb <0.35, 0.45, 0.65> }
light_source { <3, 6, -4> rgb 1 }
light_source { <-4, 3, -1> rgb 0.3 shadowless }

plane { y, 0 pigment { checker rgb <0.95, 0.95, 0.9> rgb <0.25, 0.35, 0.25> scale 0.6 } }

// the marble around the camera, off centre so that it bends the view
sphere {
  <0.12, 1.05, -2.0>, 0.45
  pigment { rgbf <1, 0.95, 0.9, 0.92> }
  interior { ior 1.3 }
}

// a diamond ball: ior 2.4 keeps rays inside
sphere {
  <0.9, 0.75, 1.6>, 0.75
  pigment { rgbf <0.92, 1, 0.95, 0.96> }
  finish { ambient 0 diffuse 0.05 reflection 0.25 phong 0.8 }
  interior { ior 2.4 }
}
// a tinted block that both filters and transmits
box {
  <-2, 0, 2.6>, <-0.6, 1.4, 3.0>
  pigment { rgbft <1, 0.45, 0.4, 0.55, 0.3> }
  finish { phong 0.5 }
}
// a wall to see through them
box { <-2.4, 0, 4.0>, <2.6, 2.2, 4.3> pigment { rgb <0.85, 0.7, 0.3> } }
cylinder { <1.9, 0, 3.4>, <1.9, 1.8, 3.4>, 0.25 pigment { rgb <0.3, 0.5, 0.85> } }
