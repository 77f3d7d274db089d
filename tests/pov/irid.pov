// irid.pov: finish { irid } (thin-film iridescence) on diffuse light and phong highlights
// (left), on a mirror with the film's thickness varied by turbulence (middle), on glass:
// its reflection, highlights and the light through it (right), and on the transparent top
// layer of a layered texture (front; thickness given twice: the last counts); a
// shadowless light is tinted too. Identical pixels with POV-Ray 3.7.
// Features: irid amount, thickness, turbulence (float and vector), layered textures.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 55 }
light_source { <-4, 6, -5> rgb 1 }
light_source { <5, 3, -4> rgb <0.5, 0.5, 0.6> shadowless }
light_source { <0, 8, 2> rgb 0.4 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
// irid on diffuse light and highlights, no turbulence
sphere { <-2, 1, 0>, 1
  pigment { rgb <0.6, 0.5, 0.4> }
  finish { diffuse 0.7 phong 0.6 phong_size 30 irid { 0.5 thickness 0.6 } } }
// irid on a mirror, thickness varied by turbulence
sphere { <0, 1, 0.5>, 1
  pigment { rgb 0.2 }
  finish { diffuse 0.3 specular 0.8 roughness 0.01 reflection 0.6
           irid { 0.4 thickness 1.2 turbulence 0.3 } } }
// glass: irid on its reflection and on the light it lets through the highlights
sphere { <2, 1, 0>, 1
  pigment { rgbf <1, 1, 1, 0.9> }
  finish { ambient 0 diffuse 0.1 specular 0.6 roughness 0.005 reflection 0.1
           irid { 0.7 thickness 0.3 turbulence <0.5, 9, 9> } }
  interior { ior 1.5 } }
// a layered texture: only the top layer is iridescent
box { <-3, 0, -2.5>, <3, 0.2, -1.8>
  texture { pigment { rgb <0.3, 0.6, 0.9> } finish { diffuse 0.8 } }
  texture { pigment { rgbt <1, 1, 1, 0.6> } finish { diffuse 0.5 irid { 0.8 thickness 2 thickness 0.9 } } } }
