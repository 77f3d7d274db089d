// default.pov: nimbus's default scene, a still life on a checkered floor: a glass ball, a
// mirror ball, a golden torus and the classic CSG emblem (a cube rounded by a sphere and
// bored through by three cylinders). A spotlight is the key light, a point light behind
// the objects gives a rim, and a shadowless light fills the shadows softly.
// Renders the same in POV-Ray 3.7:  povray +Idefault.pov +W640 +H480
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera {
  location <0.6, 2.3, -6.2>
  look_at <0.1, 0.75, 0.4>
  angle 46
}

background { rgb <0.60, 0.66, 0.74> }

// key: a warm spotlight from the upper left
light_source {
  <-5, 7.5, -5> color rgb <1.0, 0.94, 0.84>
  spotlight
  point_at <0, 0.5, 0.5>
  radius 16
  falloff 34
  tightness 2
}
// rim: a cool point light behind the objects
light_source { <4, 4.5, 6> color rgb <0.45, 0.52, 0.65> }
// fill: soft and shadowless, from the camera's side
light_source { <3, 3, -8> color rgb 0.22 shadowless }

// floor: a checkerboard with a hint of gloss
plane {
  y, 0
  texture {
    pigment { checker color rgb <0.86, 0.84, 0.78> color rgb <0.16, 0.19, 0.24> scale 0.9 }
    finish { ambient 0.06 diffuse 0.8 specular 0.15 roughness 0.02 reflection 0.08 }
  }
}
// a backdrop far behind, so the reflections have something to show
plane {
  z, 14
  pigment { color rgb <0.52, 0.58, 0.66> }
  finish { ambient 0.25 diffuse 0.5 }
}

// glass ball
sphere {
  <0.15, 0.802, 0.25>, 0.8
  texture {
    pigment { color rgbf <0.97, 0.99, 1.0, 0.94> }
    finish { ambient 0 diffuse 0.04 phong 0.9 phong_size 160 reflection 0.05 }
  }
  interior { ior 1.5 }
}

// mirror ball
sphere {
  <1.85, 0.622, 1.25>, 0.62
  texture {
    pigment { color rgb 0.02 }
    finish { ambient 0 diffuse 0.02 reflection 0.92 specular 0.7 roughness 0.005 }
  }
}

// golden torus lying on the floor, with a small red ball resting in it
torus {
  0.45, 0.18
  texture {
    pigment { color rgb <0.45, 0.30, 0.08> }
    finish {
      ambient 0.04 diffuse 0.45 brilliance 2
      reflection rgb <0.55, 0.42, 0.18>
      phong 0.7 phong_size 70
    }
  }
  translate <1.5, 0.182, -1.0>
}
sphere {
  <1.5, 0.349, -1.0>, 0.3
  texture {
    pigment { color rgb <0.75, 0.08, 0.06> }
    finish { phong 0.6 phong_size 90 }
  }
}

// the CSG emblem: (cube ∩ sphere) − three cylinders
difference {
  intersection {
    box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> }
    sphere { <0, 0, 0>, 0.8 }
  }
  cylinder { <-1, 0, 0>, <1, 0, 0>, 0.36 }
  cylinder { <0, -1, 0>, <0, 1, 0>, 0.36 }
  cylinder { <0, 0, -1>, <0, 0, 1>, 0.36 }
  texture {
    pigment { color rgb <0.20, 0.45, 0.80> }
    finish { ambient 0.05 diffuse 0.7 specular 0.4 roughness 0.03 }
  }
  rotate y * 35
  translate <-1.65, 0.6002, 1.0>
}

// a little cone standing on a round coaster
cone {
  <-0.8, 0.008, -1.25>, 0.28, <-0.8, 0.75, -1.25>, 0.0
  texture { pigment { color rgb <0.95, 0.78, 0.25> } finish { phong 0.4 } }
}
disc {
  <-0.8, 0.004, -1.25>, y, 0.42
  texture { pigment { color rgb <0.8, 0.25, 0.3> } finish { diffuse 0.7 } }
}
