// #default { camera } sets where camera statements and declared cameras start.
#version 3.7;
#default { camera { location <0,1,-5> angle 60 } }
#declare C = camera { look_at <0.5,0,0> }
camera { C rotate y*10 }
sphere { <0,0,2>, 1 pigment { rgb 1 } }
light_source { <2,3,-4> rgb 1 }
