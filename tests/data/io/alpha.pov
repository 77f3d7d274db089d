// Alpha reference for tests/test_png.c: a box with transmit T (crossed twice, so its
// alpha is 1-T*T) in front of a background with transmit BT, written with +UA.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <0,0,-10> look_at 0 right 4*x up 3*y }
#ifndef (BT) #declare BT = 1; #end
background { rgbt <0.2, 0.4, 0.6, BT> }
#ifndef (T) #declare T = 0.5; #end
box { <-2,-1.5,0>, <0,1.5,1> pigment { rgbt <0.8, 0.4, 0.1, T> } finish { ambient 0 diffuse 0 emission 1 } }
