// sor: closed and open surfaces of revolution, sturm, a transformed sor, CSG with a sor
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -11> look_at <0, 1, 0> angle 50 }
light_source { <-20, 30, -25> color rgb 1 }
light_source { <25, 10, -5> color rgb 0.4 }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
// a closed goblet
sor { 9, <0,-0.2>, <0.6,0>, <0.3,0.4>, <0.1,0.9>, <0.2,1.4>, <0.9,1.8>, <1.1,2.4>, <1.0,2.6>, <0.9,2.8>
  pigment { color rgb <1, 0.3, 0.2> } translate <-4, 0, 0> }
// the same, open: its inside shows
sor { 9, <0,-0.2>, <0.6,0>, <0.3,0.4>, <0.1,0.9>, <0.2,1.4>, <0.9,1.8>, <1.1,2.4>, <1.0,2.6>, <0.9,2.8>
  open pigment { color rgb <0.2, 0.8, 0.3> } rotate -30*x translate <-1.3, 0.3, 0> }
// a sphere-like sor with sturm
sor { 7, <0,-1.2>, <0.01,-1>, <0.8,-0.6>, <1,0>, <0.8,0.6>, <0.01,1>, <0,1.2>
  sturm pigment { color rgb <0.2, 0.4, 1> } translate <1.4, 1, 0> }
// a cone-like sor, scaled
sor { 5, <1.2,-0.5>, <1,0>, <0.5,1>, <0.01,2>, <0,2.5>
  pigment { color rgb <0.9, 0.3, 0.9> } scale <1, 1.2, 0.8> translate <4.2, 0, 0> }
// intersection with a box
intersection {
  sor { 6, <0,0>, <1,0.1>, <1.2,0.6>, <0.6,1.2>, <0.9,1.6>, <1,2> }
  box { <-2,-1,-0.2>, <2,3,2> }
  pigment { color rgb <1, 0.8, 0.1> } rotate 40*y translate <2.5, 0, -3> }
