// Reference ramp for tests/test_png.c: pixel K = 160*row + column holds rgb V with
// V = LO + (HI-LO)*K/19199, so every pixel's working value is known exactly.
// See make-ref.sh for the povray command lines that made the ramp*.png files here.
#ifndef (VER) #declare VER = 3.7; #end
#version VER;
#ifdef (AG) global_settings { assumed_gamma AG } #end
#ifndef (LO) #declare LO = 0; #end
#ifndef (HI) #declare HI = 1; #end
camera { orthographic location <80,60,-10> look_at <80,60,0> right 160*x up 120*y }
#declare N = 160*120;
#declare J = 0;
#while (J < 120)
 #declare I = 0;
 #while (I < 160)
  #declare K = J*160 + I;
  #declare V = LO + (HI-LO)*K/(N-1);
  box { <I, 119-J, 0>, <I+1, 120-J, 1> pigment { rgb V } finish { ambient 0 diffuse 0 emission 1 } }
  #declare I = I + 1;
 #end
 #declare J = J + 1;
#end
