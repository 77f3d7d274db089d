// includes.pov: a still life built only from POV-Ray's standard include files: textures,
// stones, woods, metals, glass and a sky, with shapes.inc's rounded box macro.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "textures.inc"
#include "stones.inc"
#include "woods.inc"
#include "metals.inc"
#include "golds.inc"
#include "glass.inc"
#include "skies.inc"
#include "shapes.inc"

camera { location <0, 2.2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 8, -6> color White }
light_source { <5, 4, -3> color rgb 0.4 shadowless }
sky_sphere { S_Cloud1 }

plane { y, 0 texture { T_Wood10 scale 0.6 rotate y*20 } }
object { Round_Box(<-2.6, 0, -0.4>, <-1.4, 1.2, 0.8>, 0.15, 0) texture { T_Stone8 } }
sphere { <0, 0.7, 0>, 0.7 texture { T_Gold_3C } }
sphere { <1.8, 0.6, -0.2>, 0.6 material { M_Glass3 } }
box { <-0.6, 0, -1.8>, <0.2, 0.4, -1.0> rotate y*25 texture { Jade } }
cylinder { <1.2, 0, -1.6>, <1.2, 0.9, -1.6>, 0.25 texture { White_Marble } }
torus { 0.35, 0.1 translate <-0.9, 0.1, -1.9> texture { T_Chrome_4C } }
