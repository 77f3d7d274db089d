// triangle and smooth_triangle: flat and smooth faces, swapped vertex orders, shared edges and vertices, transforms (rotate, non-uniform scale, matrix), a smooth triangle whose normals disagree (POV-Ray drops it), degenerate triangles, inverse, a triangle in a difference
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.8, 0> angle 50 }
light_source { <-20, 30, -25> color rgb 1 }
light_source { <25, 10, -5> color rgb 0.4 }
plane { y, 0 pigment { checker color rgb <0.8, 0.8, 0.7> color rgb <0.5, 0.5, 0.45> } }
// a fan of flat triangles around a vertex, alternate vertex orders
#declare I = 0;
#while (I < 6)
  triangle { <0, 0, 0>, <cos(radians(60*I)), 0.3, sin(radians(60*I))>,
             <cos(radians(60*I+60)), 0.3*(mod(I,2)+0.5), sin(radians(60*I+60))>
    pigment { color rgb <0.2 + 0.13*I, 0.8 - 0.1*I, 0.4> } finish { phong 0.5 }
    #if (mod(I, 2) = 1) rotate 0*y #end
    scale 1.3 translate <-3.2, 1.0, 0> }
  #declare I = I + 1;
#end
// smooth triangles: a faceted half dome with interpolated normals
#declare N = 8;
#declare J = 0;
#while (J < N)
  #declare A0 = radians(180*J/N); #declare A1 = radians(180*(J+1)/N);
  #declare P0 = <cos(A0), 0, sin(A0)>; #declare P1 = <cos(A1), 0, sin(A1)>;
  smooth_triangle { <0, 1, 0>, <0, 1, 0>, P0, P0 + <0, 0.3, 0>, P1, P1 + <0, 0.3, 0>
    pigment { color rgb <1, 0.7, 0.3> } finish { phong 0.8 phong_size 40 } scale 1.4 translate <0, 0.01, 0.5> }
  #declare J = J + 1;
#end
// rotated and non-uniformly scaled smooth triangle
smooth_triangle { <-1, 0, 0>, <-1, 1, -1>, <1, 0, 0>, <1, 1, -1>, <0, 1.5, 0>, <0, 1, -0.2>
  pigment { color rgb <0.3, 0.5, 1> } finish { specular 0.6 roughness 0.02 }
  scale <1.2, 0.8, 1> rotate <-20, 30, 10> translate <3, 0.8, -0.5> }
// matrix transform of a flat triangle
triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> pigment { color rgb <0.9, 0.2, 0.6> }
  matrix <1, 0.3, 0, 0, 1, 0, 0.4, 0, 1, 0, 0, 0> translate <1.3, 0.2, -2.5> }
// smooth triangle whose normals point to both sides: POV-Ray drops it (degenerate)
smooth_triangle { <-1, 0, 0>, <0, 0, -1>, <1, 0, 0>, <0, 0, 1>, <0, 1, 0>, <0, 0, -1>
  pigment { color rgb 1 } translate <-1.5, 0.2, -2.5> }
// degenerate triangles: colinear points, a repeated point
triangle { <0, 0, 0>, <1, 1, 1>, <2, 2, 2> pigment { color rgb 1 } }
triangle { <0, 0, 0>, <0, 0, 0>, <1, 0, 1> pigment { color rgb 1 } }
// inverse does nothing to a triangle; in a difference it cuts nothing and is kept where outside
triangle { <-0.5, 0, 0>, <0.5, 0, 0>, <0, 0.8, 0> inverse pigment { color rgb <0.2, 1, 0.3> } translate <0.2, 0.1, -3> }
difference {
  box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> }
  triangle { <-1, 0.6, -1>, <1, 0.6, -1>, <0, 0.6, 1> }
  pigment { color rgb <0.7, 0.7, 1> } rotate 20*y translate <3.3, 0, -3> }
// a triangle seen edge-on (parallel to the rays' plane)
triangle { <0, 0, 0>, <0, 1, 0>, <0, 0, 1> pigment { color rgb 1 } translate <0, 2.5, -9> }
