// area_illumination: area lights lit lightlet by lightlet (diffuse, phong and specular per
// grid point, POV-Ray's ComputeFullAreaDiffuseLight), one light adaptive.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 55 }
light_source { <0, 2.2, -1> rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 area_illumination on }
light_source { <-4, 5, -3> rgb 0.5 area_light <1, 0, 0>, <0, 1, 0>, 3, 3 adaptive 1 area_illumination on }
plane { y, 0 pigment { rgb 0.8 } finish { phong 0.6 specular 0.4 } }
sphere { <0, 0.6, 0.5>, 0.6 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.8 phong_size 80 } }
box { <-2, 0, -0.5>, <-1.2, 1, 0.3> pigment { rgb <0.3, 0.8, 0.4> } finish { specular 0.5 } }
