// text with POV-Ray's built-in fonts: internal 1 timrom, 2 cyrvetic, 3 crystal, others povlogo.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <1.5,0.5,-4> look_at <1.5,0.3,0> }
light_source { <3,5,-4> rgb 1 }
text { internal 1 "Abc" 0.3, 0 pigment { rgb <1,0.3,0.2> } translate <0,0.9,0> }
text { internal 2 "Abc" 0.3, 0 pigment { rgb <0.2,1,0.3> } translate <2,0.9,0> }
text { internal 3 "Abc" 0.3, 0 pigment { rgb <0.2,0.3,1> } translate <0,-0.3,0> }
text { internal 0 "Ab", 0.3, 0 pigment { rgb 1 } translate <2,-0.3,0> }
