// bicubic_types.pov: bicubic_patch of type 0 and type 1 with several flatness and step
// settings side by side (flatness 0 never stops early; steps 0 are the two corner
// triangles), a degenerate corner (a collapsed u = 0 edge), and the old positional form.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -32> look_at <0, 0, 0> angle 50 }
light_source { <-10, 20, -30> color rgb 1 }
light_source { <12, -6, -8> color rgb 0.4 }
background { rgb <0.1, 0.1, 0.15> }
#macro Pts()
   < 0.0, 0.0, 2.0>, < 1.0, 0.0, 0.0>, < 2.0, 0.0, 0.0>, < 3.0, 0.0, -2.0>,
   < 0.0, 1.0, 0.0>, < 1.0, 1.0, 3.0>, < 2.0, 1.0, 0.0>, < 3.0, 1.0,  0.0>,
   < 0.0, 2.0, 0.0>, < 1.0, 2.0, 0.0>, < 2.0, 2.0, -3.0>, < 3.0, 2.0,  0.0>,
   < 0.0, 3.0, 2.0>, < 1.0, 3.0, 0.0>, < 2.0, 3.0, 0.0>, < 3.0, 3.0, -2.0>
#end
#macro Place(X, Y)
   translate <-1.5, -1.5, 0> rotate <30, -50, 0> translate <X, Y, 0>
   pigment { rgb <0.6 + X / 40, 0.6 + Y / 30, 0.7> } finish { phong 0.8 }
#end
bicubic_patch { type 0 flatness 0 u_steps 0 v_steps 0 Pts() Place(-9, 5) }
bicubic_patch { type 0 flatness 0.1 u_steps 3 v_steps 3 Pts() Place(-3, 5) }
bicubic_patch { type 0 flatness 0.01 u_steps 4 v_steps 3 Pts() Place(3, 5) }
bicubic_patch { type 0 u_steps 2 v_steps 6 Pts() Place(9, 5) }
bicubic_patch { type 1 flatness 0 u_steps 1 v_steps 1 Pts() Place(-9, -1) }
bicubic_patch { type 1 flatness 0.2 u_steps 4 v_steps 4 Pts() Place(-3, -1) }
bicubic_patch { type 1 flatness 0.001 u_steps 6 v_steps 6 Pts() Place(3, -1) }
bicubic_patch { type 1 flatness 0.5 u_steps 8 v_steps 3 Pts() Place(9, -1) }
bicubic_patch { 1 3 3 Pts() Place(-6, -7) }
bicubic_patch { 2 0.05 4 4 Pts() Place(0, -7) }
bicubic_patch { type 1 u_steps 4 v_steps 4
   <0, 0, 0>, <0, 0, 0>, <0, 0, 0>, <0, 0, 0>,
   <1, 0, 1>, <1, 1, 0>, <1, 2, 0>, <1, 3, -1>,
   <2, 0, 0>, <2, 1, 0>, <2, 2, 2>, <2, 3, 0>,
   <3, 0, 0>, <3, 1, 0>, <3, 2, 0>, <3, 3, 0>
   Place(6, -7) }
