// light_group_copies.pov: POV-Ray's rules for groups inside groups and lights inside
// plain unions: a copied group (object { Inner }) inside a group is lit by both groups'
// lights (the copy forgets its own list, so the outer group reaches its sphere); a group
// light with looks_like; a light in a union inside a group lights the whole scene;
// `global_lights` without a value means on. Identical pixels with POV-Ray 3.7.
// Features: light_group, object { } of a declared group, looks_like, global_lights.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-5, 8, -5> rgb <0.5, 0.5, 0.5> }
plane { y, 0 pigment { rgb 0.7 } }
#declare Inner = light_group {
  sphere { <0, 0, 0>, 0.5 pigment { rgb 1 } }
  light_source { <0, 3, -5> rgb <1, 1, 0> }
}
// a copied group inside a group: its sphere is lit by both groups' lights
light_group {
  object { Inner translate <-1.5, 0.5, 0> }
  light_source { <0, 5, -3> rgb <0, 0.5, 1> }
  light_source { <2, 1, -3> rgb <1, 0, 0>
    looks_like { sphere { 0, 0.2 pigment { rgb 1 } finish { ambient 0 diffuse 1 } } } }
  light_source { <-3, 1, -3> rgb <0, 1, 0> }
  translate <0, 0, 1>
}
// a light inside a plain union inside a group stays global
light_group {
  box { <0.5, 0, -0.5>, <1.5, 1, 0.5> pigment { rgb 1 } }
  union { sphere { <2.5, 0.4, 0>, 0.4 pigment { rgb 1 } } light_source { <6, 2, -4> rgb <0.6, 0, 0.6> } }
  light_source { <0, 4, -6> rgb <0.3, 0.3, 0.3> }
  global_lights
}
