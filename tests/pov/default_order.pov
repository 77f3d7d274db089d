// default_order: an object without a texture takes the #default texture as it is when the
// object joins the scene (POV-Ray's Post_Process), not the last #default of the file: the
// spheres before `#default { finish { ambient 0.5 } }` keep ambient 0.2, the declared
// object takes the default of where it is used, and the final blue default reaches nothing.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 }
light_source { <0, 5, -10> rgb 1 }
#declare O = sphere { <0, -1.2, 0>, 0.5 }
#default { pigment { rgb <1, 0, 0> } finish { ambient 0.2 } }
sphere { <-1, 0, 0>, 0.8 }
union { sphere { <0, 1.2, 0>, 0.4 } sphere { <0, -0.3, 0>, 0.3 } }
#default { finish { ambient 0.5 } }
sphere { <1, 0, 0>, 0.8 }
object { O }
#default { pigment { rgb <0, 0, 1> } }
