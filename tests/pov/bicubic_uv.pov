// bicubic_uv.pov: bicubic_patch textured by uv_mapping (the patch's own (u, v), and
// uv_vectors remapping it), a texture that moves with the patch, and transformed patches
// (scale, rotate, matrix) whose subdivision follows the moved control points.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -16> look_at <0, 0, 0> angle 45 }
light_source { <-10, 20, -30> color rgb 1 }
light_source { <12, 6, -8> color rgb 0.5 }
background { rgb <0.1, 0.1, 0.15> }
#macro Pts()
   < 0.0, 0.0, 2.0>, < 1.0, 0.0, 0.0>, < 2.0, 0.0, 0.0>, < 3.0, 0.0, -2.0>,
   < 0.0, 1.0, 0.0>, < 1.0, 1.0, 0.0>, < 2.0, 1.0, 0.0>, < 3.0, 1.0,  0.0>,
   < 0.0, 2.0, 0.0>, < 1.0, 2.0, 0.0>, < 2.0, 2.0, 0.0>, < 3.0, 2.0,  0.0>,
   < 0.0, 3.0, 2.0>, < 1.0, 3.0, 0.0>, < 2.0, 3.0, 0.0>, < 3.0, 3.0, -2.0>
#end
#declare Check = pigment { checker color rgb <1, 0.2, 0.1> color rgb 1 scale 0.25 }
bicubic_patch { type 1 flatness 0.05 u_steps 4 v_steps 4 Pts()
   uv_mapping pigment { Check } finish { phong 0.6 }
   translate <-1.5, -1.5, 0> rotate <20, -40, 0> translate <-4.5, 2.6, 0> }
bicubic_patch { type 1 flatness 0.05 u_steps 4 v_steps 4 uv_vectors <0, 0>, <2, 0>, <2, 1>, <0, 0.5> Pts()
   uv_mapping pigment { gradient x color_map { [0 rgb <0, 0, 1>] [1 rgb <1, 1, 0>] } }
   translate <-1.5, -1.5, 0> rotate <20, 40, 0> translate <0, 2.6, 0> }
bicubic_patch { type 0 flatness 0.02 u_steps 5 v_steps 5 Pts()
   pigment { Check } finish { phong 0.6 }
   translate <-1.5, -1.5, 0> scale <1.3, 0.7, 1> rotate <-30, 10, 15> translate <4.5, 2.6, 0> }
bicubic_patch { type 1 flatness 0.1 u_steps 6 v_steps 6 Pts()
   pigment { Check }
   matrix <1, 0.3, 0, 0, 1, 0, 0.2, 0, 1, -1.5, -1.5, 0> scale 0.8 rotate 60 * y translate <-4.5, -2.6, 0> }
union {
   bicubic_patch { type 1 flatness 0.1 u_steps 3 v_steps 3 Pts() translate <-1.5, -1.5, 0> }
   sphere { 0, 0.6 }
   pigment { rgb <0.4, 0.9, 0.5> }
   rotate <40, 30, 0> translate <0, -2.6, 0> }
bicubic_patch { type 1 flatness 0.1 u_steps 4 v_steps 4 Pts()
   uv_mapping texture { pigment { brick color rgb 0.9 color rgb <0.7, 0.3, 0.2> scale 0.05 } }
   double_illuminate
   translate <-1.5, -1.5, 0> rotate <50, 160, 0> translate <4.5, -2.6, 0> }
plane { y, -5 pigment { rgb 0.5 } }
