// crand.pov: finish { crand } grain. POV-Ray draws its numbers from a per-thread sequence, nimbus
// from the surface point, so pixels differ but the grain has the same distribution (43.4 dB).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0,-4> look_at 0 }
light_source { <-5,5,-5> rgb 1 }
sphere { <-1.1,0,0>, 1 pigment { rgb 1 } finish { crand 0.05 } }
sphere { <1.1,0,0>, 1 pigment { rgb 1 } }
