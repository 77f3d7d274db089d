// text: strings in timrom.ttf and cyrvetic.ttf with thickness and offset, rotated.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.6, 0.6, -4> look_at <1.6, 0.4, 0> angle 50 }
light_source { <-3, 5, -6> color rgb 1 }
light_source { <4, 2, -3> color rgb 0.4 }
background { color rgb <0.2, 0.25, 0.3> }
text { ttf "timrom.ttf" "POV Ray" 0.3, 0
  pigment { color rgb <1, 0.6, 0.2> } finish { specular 0.5 }
  rotate <0, -20, 0> translate <-0.2, 0.9, 0> }
text { ttf "cyrvetic.ttf" "Text 3.7" 0.5, <0.05, 0.02, 0>
  pigment { color rgb <0.3, 0.7, 1> }
  rotate <30, 25, 0> translate <0, -0.4, 0> }
plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.5 } }
