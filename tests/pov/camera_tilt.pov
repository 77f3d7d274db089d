// camera_tilt.pov: a small city of blocks seen through a perspective camera that is given
// every vector by hand: direction (its length sets the field of view), up, right, and a
// tilted sky, then look_at, which turns the camera and rolls it onto the sky.
// Features: perspective camera (perspective, location, direction, up, right, sky,
// look_at), #while loops, box, cylinder, cone, parallel light.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  perspective
  location <-6, 4.5, -8.5>
  direction <0, 0, 1.4>
  up <0, 1, 0>
  right <4/3, 0, 0>
  sky <0.35, 1, 0>
  look_at <0.5, 0.8, 0.5>
}

background { rgb <0.85, 0.6, 0.45> }
light_source { <-20, 30, -10> rgb <1, 0.95, 0.85> parallel point_at <0, 0, 0> }
light_source { <10, 8, -12> rgb 0.3 shadowless }

plane { y, 0 pigment { rgb <0.45, 0.5, 0.45> } }

// blocks on a grid; heights from a simple formula so the skyline is uneven
#declare Ix = 0;
#while (Ix < 5)
  #declare Iz = 0;
  #while (Iz < 5)
    #declare H = 0.4 + mod(Ix * 7 + Iz * 3, 5) * 0.45;
    box {
      <-0.35, 0, -0.35>, <0.35, H, 0.35>
      translate <(Ix - 2) * 1.2, 0, (Iz - 2) * 1.2>
      pigment { rgb <0.55 + 0.08 * Ix, 0.6, 0.95 - 0.1 * Iz> }
      finish { diffuse 0.75 }
    }
    #declare Iz = Iz + 1;
  #end
  #declare Ix = Ix + 1;
#end

// a tower with a spire
cylinder { <3.6, 0, 3.6>, <3.6, 3.2, 3.6>, 0.4 pigment { rgb <0.9, 0.9, 0.85> } }
cone { <3.6, 3.2, 3.6>, 0.5, <3.6, 4.4, 3.6>, 0 pigment { rgb <0.7, 0.2, 0.15> } }
