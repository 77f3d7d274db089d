// The standard include files' textures: textures.inc (with finish.inc), stones.inc, woods.inc,
// metals.inc and golds.inc, used as scenes use them (identifiers, modifiers after them).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "textures.inc"
#include "stones.inc"
#include "woods.inc"
#include "metals.inc"
#include "golds.inc"
camera { location <0, 4, -9> look_at <0, 0.8, 0> angle 52 }
light_source { <-6, 10, -8> White }
light_source { <6, 6, -4> Gray40 shadowless }
background { rgb <0.15, 0.2, 0.3> }
plane { y, 0 texture { T_Stone7 scale 2 } }
sphere { <-3, 1, 2.2>, 1 texture { T_Wood10 scale 0.6 rotate <20, 40, 0> } }
sphere { <-1, 1, 2.2>, 1 texture { Jade scale 0.5 } }
sphere { < 1, 1, 2.2>, 1 texture { T_Stone10 } }
sphere { < 3, 1, 2.2>, 1 texture { T_Gold_3C } }
sphere { <-3, 0.8, 0>, 0.8 texture { DMFWood4 scale 0.3 } }
sphere { <-1, 0.8, 0>, 0.8 texture { Brown_Agate scale 0.6 } }
sphere { < 1, 0.8, 0>, 0.8 texture { T_Chrome_4D } }
sphere { < 3, 0.8, 0>, 0.8 pigment { Blue_Sky scale 0.5 } finish { Shiny } }
box { <-3.8, 0, -2.2>, <-2.2, 0.5, -1.2> texture { T_Grnt15 } }
box { <-1.8, 0, -2.2>, <-0.2, 0.5, -1.2> texture { Cherry_Wood scale 0.2 } }
box { < 0.2, 0, -2.2>, < 1.8, 0.5, -1.2> texture { PinkAlabaster } }
box { < 2.2, 0, -2.2>, < 3.8, 0.5, -1.2> texture { T_Stone1 } texture { pigment { checker rgbt 1 rgbt <0, 0, 1, 0.6> scale 0.2 } } }
