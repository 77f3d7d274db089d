// fog_constant: two constant fogs (fog_type 1) over a checkered floor, spheres at several
// depths and the background, which fogs like any surface (a ray that misses is fogged over
// POV-Ray's 2e10). A fog without distance is ignored; a bare float is the distance. The
// second light has media_attenuation: fog dims it on the way (shadow rays get the fogs'
// attenuation only). Inside the solid glass sphere there is no fog (hollow rule); inside
// the hollow one there is.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -8> look_at <0, 1, 0> angle 60 }
background { rgb <0.1, 0.2, 0.5> }
light_source { <-10, 20, -15> rgb 0.6 }
light_source { <10, 8, -5> rgb 2 media_attenuation on }
fog { distance 18 color rgb <0.8, 0.8, 0.9> }
fog { 40 rgb <0.6, 0.3, 0.1> }   // bare float: the distance, with a warning
fog { color rgb 1 }              // no distance: no effect
plane { y, 0 pigment { checker rgb <1, 1, 1>, rgb <0.2, 0.6, 0.2> } }
sphere { <-2, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 } }
sphere { <1.5, 1, 6>, 1 pigment { rgb <0.2, 0.4, 1> } }
sphere { <4, 1.5, 20>, 1.5 pigment { rgb <1, 1, 0.2> } }
sphere { <0.5, 1.2, 12>, 1.2 pigment { rgbt <1, 1, 1, 0.9> } }
sphere { <-3.5, 1.2, 12>, 1.2 pigment { rgbt <1, 1, 1, 0.9> } hollow }
