// marbles.pov: six hundred marbles laid out on a golden-angle spiral (a sunflower head),
// glass, chrome and coloured ones, around a big mirror ball. A heavy scene for the
// benchmark: many objects for the bounding hierarchy, and reflection and refraction
// between them. Colours and sizes come from simple formulas, so no random numbers.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }

camera {
  location <0, 9, -13>
  look_at <0, 0, -0.5>
  angle 46
}

background { color rgb <0.5, 0.55, 0.62> }
light_source { <-10, 18, -8> color rgb 1 }
light_source { <12, 6, -10> color rgb 0.3 shadowless }

plane {
  y, 0
  pigment { checker color rgb 0.75 color rgb 0.55 scale 2 }
  finish { diffuse 0.7 reflection 0.05 }
}

sphere {
  <0, 1.6, 0>, 1.6
  pigment { color rgb 0.02 }
  finish { ambient 0 diffuse 0.02 reflection 0.9 specular 0.6 roughness 0.004 }
}

#declare Golden = 137.50776;
#declare N = 600;
#declare I = 40;
#while (I < N)
  #declare R = 0.27 * sqrt(I);
  #declare A = radians(I * Golden);
  #declare S = 0.13 + 0.04 * mod(I * 7, 3);
  #declare K = mod(I * 11, 9);
  sphere {
    <R * cos(A), S + 0.001, R * sin(A)>, S
    #if (K = 0)
      pigment { color rgbf <0.95, 0.98, 1.0, 0.92> }
      finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 120 reflection 0.05 }
      interior { ior 1.5 }
    #elseif (K = 1)
      pigment { color rgb 0.05 }
      finish { ambient 0 diffuse 0.05 reflection 0.85 }
    #else
      pigment { color rgb <0.5 + 0.5 * sin(I * 0.3), 0.5 + 0.5 * sin(I * 0.3 + 2.1),
                           0.5 + 0.5 * sin(I * 0.3 + 4.2)> }
      finish { phong 0.6 phong_size 60 }
    #end
  }
  #declare I = I + 1;
#end
