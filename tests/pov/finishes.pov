// finishes.pov: a sample board of surface finishes, seen through an orthographic camera
// so every ball has the same size. Rows from top: diffuse and brilliance; phong and
// phong_size; specular and roughness; ambient (grey, coloured, and pure ambient).
// Features: orthographic camera (location, look_at, up, right), finish ambient (float and
// colour), diffuse, brilliance, phong, phong_size, specular, roughness, #declare finish.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  orthographic
  location <0, 0, -10>
  look_at <0, 0, 0>
  right x * 10
  up y * 7.5
}

background { rgb <0.22, 0.22, 0.25> }
light_source { <-8, 9, -12> rgb 1 }
light_source { <10, -2, -8> rgb 0.2 }

// a back board, slightly lit, for shadows
plane { z, 1.2 pigment { rgb <0.45, 0.45, 0.5> } finish { ambient 0.15 diffuse 0.5 } }

#declare Ball = sphere { <0, 0, 0>, 0.78 }
#declare Red = pigment { rgb <0.8, 0.2, 0.15> }
#declare Dx = 1.9;
#declare Y1 = 2.7;
#declare Y2 = 0.9;
#declare Y3 = -0.9;
#declare Y4 = -2.7;

// diffuse and brilliance
object { Ball pigment { Red } finish { diffuse 0.3 } translate <-2*Dx, Y1, 0> }
object { Ball pigment { Red } finish { diffuse 0.6 } translate <-Dx, Y1, 0> }
object { Ball pigment { Red } finish { diffuse 0.9 } translate <0, Y1, 0> }
object { Ball pigment { Red } finish { diffuse 0.9 brilliance 4 } translate <Dx, Y1, 0> }
object { Ball pigment { Red } finish { diffuse 0.9 brilliance 0.4 } translate <2*Dx, Y1, 0> }

// phong highlights, broad to tight
#declare Blue = pigment { rgb <0.15, 0.3, 0.8> }
object { Ball pigment { Blue } finish { phong 0.3 phong_size 4 } translate <-2*Dx, Y2, 0> }
object { Ball pigment { Blue } finish { phong 0.6 phong_size 15 } translate <-Dx, Y2, 0> }
object { Ball pigment { Blue } finish { phong 0.9 phong_size 60 } translate <0, Y2, 0> }
object { Ball pigment { Blue } finish { phong 1.0 phong_size 250 } translate <Dx, Y2, 0> }
object { Ball pigment { Blue } finish { phong 0.8 phong_size 40 brilliance 2.5 } translate <2*Dx, Y2, 0> }

// specular highlights: the roughness gets smaller to the right
#declare Green = pigment { rgb <0.2, 0.65, 0.25> }
object { Ball pigment { Green } finish { specular 0.6 roughness 0.2 } translate <-2*Dx, Y3, 0> }
object { Ball pigment { Green } finish { specular 0.6 roughness 0.05 } translate <-Dx, Y3, 0> }
object { Ball pigment { Green } finish { specular 0.8 roughness 0.015 } translate <0, Y3, 0> }
object { Ball pigment { Green } finish { specular 1.0 roughness 0.003 } translate <Dx, Y3, 0> }
object { Ball pigment { Green } finish { specular 0.7 roughness 0.02 phong 0.4 } translate <2*Dx, Y3, 0> }

// ambient: none, some, strong, coloured, and ambient alone (a flat disc)
#declare Gold = pigment { rgb <0.9, 0.7, 0.3> }
object { Ball pigment { Gold } finish { ambient 0 } translate <-2*Dx, Y4, 0> }
object { Ball pigment { Gold } finish { ambient 0.3 } translate <-Dx, Y4, 0> }
object { Ball pigment { Gold } finish { ambient 0.6 diffuse 0.4 } translate <0, Y4, 0> }
object { Ball pigment { Gold } finish { ambient rgb <0.1, 0.3, 0.6> } translate <Dx, Y4, 0> }
object { Ball pigment { Gold } finish { ambient 1 diffuse 0 } translate <2*Dx, Y4, 0> }
