// mesh: flat and smooth triangles, per-triangle texture identifiers, uv_vectors, inside_vector (a closed octahedron used in CSG), a declared mesh used twice with transforms, hierarchy
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -9> look_at <0, 0.8, 0> angle 50 }
light_source { <-20, 30, -25> color rgb 1 }
light_source { <25, 10, -5> color rgb 0.4 }
plane { y, 0 pigment { color rgb <0.8, 0.8, 0.7> } }
#declare T_Red = texture { pigment { color rgb <1, 0.2, 0.1> } finish { phong 0.6 } }
#declare T_Blue = texture { pigment { color rgb <0.2, 0.3, 1> } finish { phong 0.6 } }
#declare T_Chk = texture { pigment { checker color rgb 1 color rgb <0.2, 0.6, 0.2> scale 0.25 } }
// a closed octahedron, one texture per face pair
#declare Octa = mesh {
  triangle { <1,0,0>, <0,1,0>, <0,0,1> texture { T_Red } }
  triangle { <0,0,1>, <0,1,0>, <-1,0,0> texture { T_Blue } }
  triangle { <-1,0,0>, <0,1,0>, <0,0,-1> texture { T_Red } }
  triangle { <0,0,-1>, <0,1,0>, <1,0,0> texture { T_Blue } }
  triangle { <1,0,0>, <0,0,1>, <0,-1,0> texture { T_Chk } }
  triangle { <0,0,1>, <-1,0,0>, <0,-1,0> }
  triangle { <-1,0,0>, <0,0,-1>, <0,-1,0> texture { T_Chk } }
  triangle { <0,0,-1>, <1,0,0>, <0,-1,0> }
  inside_vector <0.1, 0.2, 1>
  hierarchy on
}
object { Octa texture { pigment { color rgb <1, 0.9, 0.2> } } scale 1.2 rotate <10, 30, 0> translate <-3, 1.3, 0> }
// CSG with the solid mesh: a sphere minus the octahedron, and their intersection
difference {
  sphere { 0, 1 pigment { color rgb <0.9, 0.9, 1> } }
  object { Octa scale 1.25 rotate 20*y }
  translate <0, 1.1, 0.5>
}
intersection {
  object { Octa scale 1.2 }
  sphere { 0, 1 pigment { color rgb <0.6, 1, 0.6> } }
  rotate <0, -25, 15> translate <3, 1.1, 0>
}
// a smooth mesh: a bumpy sheet with interpolated normals and one flat row
mesh {
  #declare I = 0;
  #while (I < 6)
    #declare J = 0;
    #while (J < 4)
      #declare P00 = <I, 0.2*sin(I + J), J>; #declare P10 = <I+1, 0.2*sin(I + 1 + J), J>;
      #declare P01 = <I, 0.2*sin(I + J + 1), J+1>; #declare P11 = <I+1, 0.2*sin(I + J + 2), J+1>;
      #declare N00 = <-0.2*cos(I+J), 1, -0.2*cos(I+J)>; #declare N10 = <-0.2*cos(I+J+1), 1, -0.2*cos(I+J+1)>;
      #declare N01 = N10; #declare N11 = <-0.2*cos(I+J+2), 1, -0.2*cos(I+J+2)>;
      #if (J = 3)
        triangle { P00, P10, P11 } triangle { P00, P11, P01 }
      #else
        smooth_triangle { P00, N00, P10, N10, P11, N11 }
        smooth_triangle { P00, N00, P11, N11, P01, N01 texture { T_Blue } }
      #end
      #declare J = J + 1;
    #end
    #declare I = I + 1;
  #end
  pigment { color rgb <1, 0.6, 0.3> } finish { phong 0.7 phong_size 30 }
  scale 0.5 translate <-1.5, 0.3, -3>
}
