// slope and aoi patterns on a sphere and a plane
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> angle 50 }
light_source { <-5, 10, -10> color rgb 1 }
sphere { <-1.1, 1, 0>, 1
  pigment { slope y color_map { [0 rgb <1,0,0>] [0.5 rgb <0,1,0>] [1 rgb <0,0,1>] } }
}
sphere { <1.1, 1, 0>, 1
  pigment { aoi color_map { [0.5 rgb 1] [1 rgb <1,0.2,0>] } }
}
plane { y, 0
  texture {
    slope { -z*0.8, 0.2, 0.9 altitude x, -2, 2 }
    texture_map {
      [0.3 pigment { rgb <0.2,0.5,0.2> }]
      [0.7 pigment { rgb <0.8,0.7,0.5> }]
    }
  }
}
