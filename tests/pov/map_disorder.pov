// Maps whose entries are out of order, which POV-Ray accepts: a density_map in an emitting
// medium (left) and a pigment color_map (right), each [0] [0.7] [0.2] [0.5] [1].
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,0,-4> look_at 0 }
background { rgb <0.1,0.1,0.2> }
box { -1, 1 pigment { rgbt 1 } hollow translate -x*1.1
  interior { media { emission 1 density { gradient x
    density_map { [0.0 rgb <1,0,0>] [0.7 rgb <0,1,0>] [0.2 rgb <0,0,1>] [0.5 rgb 0.3] [1 rgb 0] }
    scale 2 translate -x*2.1 } } } }
box { -1, 1 translate x*1.1
  pigment { gradient x
    color_map { [0.0 rgb <1,0,0>] [0.7 rgb <0,1,0>] [0.2 rgb <0,0,1>] [0.5 rgb 0.3] [1 rgb 0] }
    scale 2 translate x*0.1 }
  finish { ambient 1 diffuse 0 } }
