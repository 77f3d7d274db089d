// An isosurface whose function is a nimbus density tree (emitters with bozo erosion,
// moved by a translation), inside #ifdef (nimbus_version); POV-Ray renders the same
// function from nimbus_media.inc's emitter falloff.
#version 3.7;
#include "nimbus_media.inc"
global_settings { assumed_gamma 1 }
camera { location <0,1.2,-4> look_at <0,0.2,0> }
light_source { <3,5,-4> rgb 1 }
plane { y, -1 pigment { checker rgb 0.3 rgb 0.7 } }
#declare A = Nb_Sphere_Emitter(-0.5, 0, 0, 1, 1)
#declare B = Nb_Sphere_Emitter(0.6, 0.2, 0.1, 0.8, 0.9)
#declare Bz = function { pattern { bozo scale 0.4 } }
isosurface {
#ifdef (nimbus_version)
  density {
    subtract { 0.6, add {
      emitter { sphere { <-0.5, 0, 0>, 1 strength 1 } sphere { <0.6, 0.2, 0.1>, 0.8 strength 0.9 } },
      multiply { pattern { bozo scale 0.4 }, 0.2 } } }
    translate y*0.1
  }
#else
  function { 0.6 - (A(x, y - 0.1, z) + B(x, y - 0.1, z) + Bz(x, y - 0.1, z) * 0.2) }
#end
  threshold 0 max_gradient 2 contained_by { box { <-2,-1,-1.5>, <2,1.3,1.5> } }
  pigment { rgb <1,0.6,0.3> }
}
