// light_group.pov: light_group lights only its own objects: a sphere lit by its group's
// blue light alone (global_lights off, the default), a declared group copied and moved with
// global_lights on (the scene's light, a red light and a shadowless green one), and a group
// nested in another: the inner sphere takes the inner (yellow) light only, the outer
// group's cylinder the outer (cyan) one. Identical pixels with POV-Ray 3.7.
// Features: light_group, global_lights, #declare and object { }, nested groups, shadows of
// group lights cast by every object.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-5, 8, -5> rgb <0.6, 0.6, 0.6> }
plane { y, 0 pigment { checker rgb 1 rgb 0.5 } }
light_group {
  sphere { <-1.2, 1, 0>, 1 pigment { rgb <1, 0.8, 0.6> } }
  light_source { <4, 3, -3> rgb <0.2, 0.5, 1> }
}
#declare G = light_group {
  union {
    sphere { <0, 0, 0>, 0.7 }
    box { <-0.5, -1, -0.5>, <0.5, -0.6, 0.5> }
    pigment { rgb 1 }
  }
  light_source { <-3, 2, -4> rgb <1, 0.3, 0.2> }
  light_source { <3, 0, -4> rgb <0, 0.6, 0> shadowless }
  global_lights on
}
object { G translate <1.3, 1, 0> }
light_group {
  light_group {
    sphere { <0, 0.3, -1.5>, 0.3 pigment { rgb 1 } }
    light_source { <0, 3, -5> rgb <1, 1, 0> }
  }
  cylinder { <-2, 0.1, -2>, <2, 0.1, -2>, 0.1 pigment { rgb 1 } }
  light_source { <0, 5, -3> rgb <0, 1, 1> }
  translate x*0.2
}
