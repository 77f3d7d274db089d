// pawns.pov: chess pawns built from primitives (a sphere head, a cone body, a torus
// collar, cylinder plinths) standing on a board: glass, chrome, ivory and ebony.
// Uses #declare, object{}, union and merge, refraction, reflection, a spotlight.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera {
  location <-1.2, 3.0, -6.8>
  look_at <0.3, 0.8, 0.6>
  angle 42
}

background { color rgb <0.05, 0.06, 0.08> }

light_source {
  <-4, 9, -4> color rgb <1.0, 0.96, 0.9>
  spotlight point_at <0.3, 0, 0.6> radius 20 falloff 36 tightness 1
}
light_source { <5, 3, 5> color rgb <0.35, 0.4, 0.5> }
light_source { <0, 4, -10> color rgb 0.18 shadowless }

// the board: an 8x8 checker in a wooden frame, standing on a dark table
#declare Sq = 0.55;
box {
  <-4 * Sq, -0.12, -4 * Sq>, <4 * Sq, 0, 4 * Sq>
  texture {
    pigment { checker color rgb <0.85, 0.8, 0.68> color rgb <0.22, 0.14, 0.09> scale Sq }
    finish { diffuse 0.75 specular 0.25 roughness 0.02 reflection 0.06 }
  }
}
difference {
  box { <-4 * Sq - 0.25, -0.14, -4 * Sq - 0.25>, <4 * Sq + 0.25, 0.02, 4 * Sq + 0.25> }
  box { <-4 * Sq, -1, -4 * Sq>, <4 * Sq, 1, 4 * Sq> }
  texture { pigment { color rgb <0.35, 0.18, 0.08> } finish { phong 0.4 phong_size 30 } }
}
plane { y, -0.14 pigment { color rgb 0.12 } finish { diffuse 0.6 reflection 0.05 } }

// a pawn, 1.1 units tall, standing on y = 0, merged so glass shows no inner surfaces
#declare Pawn = merge {
  cylinder { <0, 0.001, 0>, <0, 0.12, 0>, 0.24 }
  torus { 0.2, 0.06 translate <0, 0.14, 0> }
  cone { <0, 0.12, 0>, 0.19, <0, 0.72, 0>, 0.08 }
  torus { 0.12, 0.04 translate <0, 0.72, 0> }
  sphere { <0, 0.9, 0>, 0.17 }
}

#declare Glass = texture {
  pigment { color rgbf <0.95, 0.98, 1.0, 0.93> }
  finish { ambient 0 diffuse 0.03 phong 0.9 phong_size 150 reflection 0.06 }
}
#declare Chrome = texture {
  pigment { color rgb 0.03 }
  finish { ambient 0 diffuse 0.03 reflection 0.9 specular 0.8 roughness 0.004 }
}
#declare Ivory = texture {
  pigment { color rgb <0.92, 0.88, 0.78> }
  finish { diffuse 0.75 phong 0.5 phong_size 50 }
}
#declare Ebony = texture {
  pigment { color rgb <0.04, 0.035, 0.03> }
  finish { diffuse 0.6 specular 0.6 roughness 0.01 reflection 0.08 }
}

object { Pawn texture { Glass } interior { ior 1.5 } translate <-0.5 * Sq, 0, -0.5 * Sq> }
object { Pawn texture { Chrome } translate <1.5 * Sq, 0, 0.5 * Sq> }
object { Pawn texture { Ivory } translate <-2.5 * Sq, 0, 1.5 * Sq> }
object { Pawn texture { Ebony } translate <0.5 * Sq, 0, 2.5 * Sq> }
object { Pawn texture { Ebony } translate <2.5 * Sq, 0, 2.5 * Sq> }
object { Pawn texture { Ivory } scale 0.999 translate <-1.5 * Sq, 0, -2.5 * Sq> }
