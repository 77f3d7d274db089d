// Loaded by tests/test_parse.c: declared values from an include file, used and modified.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "objects.inc"
camera { Cam }
Lamp
object { Ball transform Up texture { Bottom } texture { Top } interior { Glassy } }
object { Topped }
sphere { Ball pigment { Red } finish { Shiny } scale 2 }
