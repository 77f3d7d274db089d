// csg.pov: constructive solid geometry. A die (box and sphere intersection with spherical
// pips cut out), a lens (intersection of two spheres), a block drilled by three
// cylinders (difference), a hollowed ball made with `inverse`, and two glassy pairs of
// spheres, one joined with union (inner surfaces show) and one with merge (they do not).
// Features: union, intersection, difference, merge, inverse, object{} with #declare,
// texture{} on a CSG, rgbt transparency, shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 4.5, -7>
  look_at <0, 0.6, 0.3>
  angle 50
}

background { rgb <0.30, 0.32, 0.36> }
light_source { <-5, 10, -6> rgb 1 }
light_source { <6, 5, -6> rgb 0.3 shadowless }

plane {
  y, 0
  texture {
    pigment { checker rgb <0.55, 0.5, 0.45> rgb <0.4, 0.36, 0.32> scale 0.75 }
    finish { diffuse 0.7 }
  }
}

#declare Pip = sphere { <0, 0, 0>, 0.16 }

#declare Die = difference {
  intersection {
    box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> }
    sphere { <0, 0, 0>, 0.82 }
  }
  object { Pip translate <0, 0.64, 0> }                       // one on top
  object { Pip translate <-0.25, 0.25, -0.64> }               // two on the front
  object { Pip translate <0.25, -0.25, -0.64> }
  object { Pip translate <-0.64, 0.27, 0.27> }                // three on the left
  object { Pip translate <-0.64, 0, 0> }
  object { Pip translate <-0.64, -0.27, -0.27> }
  texture {
    pigment { rgb <0.95, 0.93, 0.88> }
    finish { phong 0.5 phong_size 30 }
  }
}

object { Die rotate y*-30 translate <-2.3, 0.6, 0.2> }

// lens
intersection {
  sphere { <0, 0, -0.9>, 1.2 }
  sphere { <0, 0, 0.9>, 1.2 }
  pigment { rgb <0.3, 0.7, 0.9> }
  rotate <-20, 35, 0>
  translate <0.1, 1.05, 1.6>
}

// drilled block
difference {
  box { <-0.7, 0, -0.5>, <0.7, 1.0, 0.5> }
  cylinder { <-0.35, -1, 0>, <-0.35, 2, 0>, 0.22 }
  cylinder { <0.35, -1, 0>, <0.35, 2, 0>, 0.22 }
  cylinder { <-1, 0.5, 0>, <1, 0.5, 0>, 0.2 }
  pigment { rgb <0.85, 0.45, 0.2> }
  rotate y*62
  translate <2.3, 0, 0.9>
}

// a ball with a bite out of it: intersection with an inverted sphere
intersection {
  sphere { <0, 0, 0>, 0.6 }
  sphere { <0.35, 0.3, -0.35>, 0.45 inverse }
  pigment { rgb <0.4, 0.8, 0.3> }
  translate <0.1, 0.6, -1.3>
}

// union versus merge of translucent spheres
#declare Glassy = texture { pigment { rgbt <0.9, 0.3, 0.3, 0.6> } finish { phong 0.6 } }
union {
  sphere { <-0.28, 0, 0>, 0.45 }
  sphere { <0.28, 0, 0>, 0.45 }
  texture { Glassy }
  translate <-1.0, 0.47, -2.5>
}
merge {
  sphere { <-0.28, 0, 0>, 0.45 }
  sphere { <0.28, 0, 0>, 0.45 }
  texture { Glassy }
  translate <1.4, 0.47, -2.4>
}
