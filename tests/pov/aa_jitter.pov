// Jittered anti-aliasing, method 1 with Jitter_Amount 0.5 on a 4x4 grid (aa_jitter2.pov:
// method 2 with the default jitter, which +A turns on with amount 1). POV-Ray's
// jitter is a fixed table indexed by the sub-pixel position, not a random generator, so
// nimbus reproduces it exactly: measured PSNR inf dB (identical images) for both methods
// with 1 and 2 threads. The bound below is the project-wide 40 dB for that reason.
// povray-options: +A0.1 +AM1 +R4 +J0.5
// psnr-min: 40 (jittered; measured inf dB: the jitter table is reproduced)
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
camera { location <0, 0, -4> look_at <0, 0, 0> angle 40 }
light_source { <2, 4, -6> color White }
background { White }
#for (I, -3, 3)
  #for (J, -2, 2)
    sphere { <I*0.42, J*0.42, 0>, 0.17 pigment { rgb <(I+3)/6, (J+2)/4, 0.5> } }
  #end
#end
cylinder { <-2, -1.4, 0.5>, <2, 1.3, 0.5>, 0.02 pigment { Black } }
