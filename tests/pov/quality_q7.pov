// +Q7: shadows and transmitted rays (the glass refracts, the blue box lets light through)
// but no mirror rays yet; POV-Ray adds reflection at +Q8. Scene of quality_q3.pov.
// povray-options: +Q7
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> angle 45 }
light_source { <-4, 7, -5> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
sphere { <-1.4, 0.8, 0>, 0.8 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.8 } }
sphere { <0.3, 0.7, -0.6>, 0.7 pigment { rgbf <0.9, 1, 0.9, 0.9> } interior { ior 1.5 } }
sphere { <1.6, 0.9, 0.6>, 0.9 pigment { rgb 0.2 } finish { reflection 0.7 } }
box { <-0.6, 0, 1.5>, <0.6, 1.6, 2> pigment { rgbt <0.2, 0.5, 0.9, 0.5> } }
