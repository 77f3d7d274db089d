// blob_basic.pov: blobs of sphere components with positive and negative strengths: a
// peanut of two overlapping spheres with a negative sphere biting its waist, a ring of
// small components that only merge where they overlap, a component whose strength is
// below the threshold (no surface of its own, it only thickens its neighbours), and a
// blob cut by a difference, and a transformed (rotated, non-uniformly scaled) blob
// casting shadows on a checkered floor.
// Features: blob, threshold, sphere components (strength keyword given and left out),
// negative strength, blob transforms, a blob in a difference, phong, shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.2, -7.5> look_at <0, 0.7, 0> angle 50 }
background { rgb <0.15, 0.2, 0.3> }
light_source { <-6, 10, -8> rgb 1 }
light_source { <5, 6, -3> rgb <0.3, 0.3, 0.35> shadowless }

plane { y, -0.6 pigment { checker rgb 0.8 rgb 0.45 scale 0.8 } }

// the peanut, bitten from above and at the front
blob {
  threshold 0.6
  sphere { <-0.9, 0, 0>, 1.5, 1 }
  sphere { <0.9, 0, 0>, 1.5, strength 1 }
  sphere { <0, 0.9, 0>, 0.9, strength -0.6 }
  sphere { <0, 0, -1.1>, 0.8, -0.7 }
  pigment { rgb <1, 0.55, 0.2> }
  finish { phong 0.6 phong_size 40 }
  translate <-1.6, 0.5, 0.5>
}

// a ring of components; neighbours overlap, so it is one surface with bumps
blob {
  threshold 0.5
  #local I = 0;
  #while (I < 8)
    sphere { <1.1 * cos(I * pi / 4), 0, 1.1 * sin(I * pi / 4)>, 0.75, 1 }
    #local I = I + 1;
  #end
  sphere { <0, 0, 0>, 0.9, 0.4 }   // alone it would stay under the threshold
  pigment { rgb <0.3, 0.7, 1> }
  finish { phong 0.4 }
  rotate <-25, 20, 0>
  translate <1.9, 0.9, 0.8>
}

// a blob in CSG: a slice taken out shows the cut
difference {
  blob {
    threshold 0.5
    sphere { <0, 0, 0>, 0.9, 1 }
    sphere { <0.6, 0.3, 0>, 0.7, 1 }
    sphere { <0.3, -0.1, -0.4>, 0.5, -0.4 }
  }
  box { <0, 0, -2>, <2, 2, 0> rotate <0, 30, 0> }
  pigment { rgb <0.9, 0.8, 0.3> }
  translate <0.2, 0.1, -1.8>
}

// a squashed, tilted blob: the transform bends the field as a whole
blob {
  threshold 0.65
  sphere { <-0.5, 0, 0>, 0.8, 1 }
  sphere { <0.5, 0.1, 0>, 0.7, 1.2 }
  sphere { <0, 0.5, 0>, 0.6, 0.9 }
  pigment { rgb <0.5, 0.9, 0.4> }
  finish { specular 0.5 roughness 0.02 }
  scale <1.2, 0.6, 1>
  rotate <0, 0, 20>
  translate <0.2, 2.2, 1.6>
}
