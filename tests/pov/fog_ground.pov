// fog_ground: ground fog (fog_type 2) with fog_offset, fog_alt, a tilted up (rotate turns
// it; translate only warns) and turbulence with its octaves, omega, lambda and turb_depth,
// under a constant fog and a declared fog used twice.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -10> look_at <0, 1, 0> angle 65 }
background { rgb <0.3, 0.5, 0.9> }
light_source { <10, 30, -20> rgb 1 }
#declare Mist = fog {
	fog_type 2
	distance 7
	color rgb <0.9, 0.9, 1>
	fog_offset 0.5
	fog_alt 0.8
	turbulence <1.5, 2, 1.2>
	octaves 4 omega 0.6 lambda 2.5
	turb_depth 0.9
}
fog { Mist rotate <0, 0, 10> translate 1 }
fog { fog_type 2 distance 30 color rgb <0.5, 0.3, 0.2> fog_offset 3 fog_alt 2 up <0, 1, 0.2> }
plane { y, 0 pigment { checker rgb 1, rgb <0.4, 0.3, 0.2> } }
sphere { <-2.5, 1, 2>, 1 pigment { rgb <1, 0.2, 0.2> } }
box { <1, 0, 4>, <3, 4, 6> pigment { rgb <0.2, 0.8, 0.3> } }
cylinder { <-6, 0, 15>, <-6, 6, 15>, 1 pigment { rgb <1, 1, 0.3> } }
