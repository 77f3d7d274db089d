// Textures from the standard include files: textures.inc, stones.inc, woods.inc, metals.inc
// (none with crand, which POV-Ray randomises per pixel).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "textures.inc"
#include "stones.inc"
#include "woods.inc"
#include "metals.inc"
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 52 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <6, 6, -4> rgb 0.5 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, 0 texture { Cork } }
sphere { <-3, 1, 2>, 1 texture { Jade } }
sphere { <-1, 1, 2>, 1 texture { Red_Marble } }
sphere { < 1, 1, 2>, 1 texture { T_Stone25 } }
sphere { < 3, 1, 2>, 1 texture { T_Wood3 } }
sphere { <-3, 0.8, -0.2>, 0.8 texture { Pine_Wood } }
sphere { <-1, 0.8, -0.2>, 0.8 texture { T_Stone35 } }
sphere { < 1, 0.8, -0.2>, 0.8 texture { Blood_Marble } }
sphere { < 3, 0.8, -0.2>, 0.8 texture { T_Brass_3A } }
box { <-3.8, 0, -2.4>, <-2.2, 0.5, -1.4> texture { DMFWood4 } }
box { <-1.8, 0, -2.4>, <-0.2, 0.5, -1.4> texture { Sapphire_Agate } }
box { < 0.2, 0, -2.4>, < 1.8, 0.5, -1.4> texture { T_Grnt15 } }
box { < 2.2, 0, -2.4>, < 3.8, 0.5, -1.4> texture { Brown_Agate } }
