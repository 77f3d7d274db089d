// Anti-aliasing in a scene with assumed_gamma 2.2 and Antialias_Gamma 1.8: POV-Ray decodes
// the working gamma, then compares colours encoded with 1/Antialias_Gamma.
// povray-options: +A0.15 +AM1 -J Antialias_Gamma=1.8
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 1, -4> look_at <0, 0, 0> }
light_source { <-3, 5, -4> color rgb 1 }
background { rgb <0.3, 0.3, 0.35> }
plane { y, -1 pigment { rgb <0.4, 0.5, 0.4> } }
sphere { <-0.8, 0, 0>, 0.9 pigment { rgb <0.9, 0.85, 0.2> } finish { specular 0.6 } }
sphere { <0.9, -0.3, -0.5>, 0.6 pigment { rgb <0.2, 0.3, 0.9> } }
