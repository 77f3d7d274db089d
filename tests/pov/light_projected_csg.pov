// light_projected_csg: projected_through a declared union (a torus and a sphere). The light
// reaches the wall only through the union; its children must have their bounds computed
// even though the declared union itself is not one of the scene's objects.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2, 3, -10> direction z look_at <-2, 2, 0> }
plane { y, 0 pigment { rgb 1 } }
plane { z, 0 pigment { rgb <0.3, 0.5, 0.7> } }
#declare Ring = union {
	torus { 2, 0.1 rotate <100, 10, 0> translate z }
	sphere { <0, 1, 0>, 0.6 }
	scale 0.4 translate <-1, 3, -7>
}
object { Ring pigment { rgb <0.6, 0.8, 0.2> } }
light_source { <0, 4, -10> rgb 2 projected_through { Ring } }
light_source { <0, 3, -9> rgb 0.5 shadowless }
