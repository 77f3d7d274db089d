// projected_shadowless.pov: a shadowless light limited by projected_through (POV-Ray tests the
// projected_through object even for shadowless lights).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,3,-6> look_at 0 }
light_source { <0,5,-2> rgb 1 shadowless projected_through { sphere { <0,2.5,-1>, 0.8 } } }
light_source { <-5,5,-5> rgb 0.2 }
plane { y, 0 pigment { rgb 1 } }
sphere { <1,1,0>, 1 pigment { rgb <1,0.5,0.2> } }
