// Containers whose base lies exactly on the floor, as people model flames and smoke: the
// cap and the plane are hit at the same depth up to rounding, so the speckle depends on
// how each intersection rounds. nimbus solves cylinders, cones and discs in POV-Ray's own
// canonical matrices, so the same pixels find the cap or the floor first.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,1.5,-4> look_at <0,0.5,0> }
light_source { <3,5,-4> rgb 1 }
plane { y, 0 pigment { checker rgb 0.2 rgb 0.8 } }
cylinder { 0, y*1.5, 0.6 pigment { rgbt 1 } hollow translate -x*0.7
  interior { media { emission <1,0.5,0.1> absorption 0.5 density { cylindrical scale 0.6 } } } }
cone { 0, 0.5, y*1.2, 0.1 pigment { rgbt 1 } hollow translate <0.9,0,0.3>
  interior { media { scattering { 1, 0.8 } density { spherical scale 0.6 translate y*0.4 } } } }
disc { 0, y, 0.35 pigment { rgb <0.9,0.2,0.1> } translate <0.2,0,-1.2> }
box { <-0.3,0,-0.3>, <0.3,0.4,0.3> rotate y*30 translate <1.6,0,-1> pigment { rgbt <0.3,0.6,1,0.7> } }
