// blob_textures.pov: component textures blended by each component's field where the ray
// meets the surface, components moved, rotated and scaled on their own (a sphere
// component scaled unevenly becomes an ellipsoid), a component texture that moves with
// its component, the blob's own texture for components that have none, `sturm` and
// `hierarchy off`.
// Features: blob, component pigment/finish/texture, per-component translate, rotate,
// scale (uniform and not) and matrix, blob texture as fallback, sturm, hierarchy off,
// blob transforms carrying component textures.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 3.5, -8> look_at <0, 0.8, 0> angle 48 }
background { rgb <0.1, 0.12, 0.15> }
light_source { <-6, 10, -9> rgb 1 }
light_source { <6, 5, -5> rgb 0.35 shadowless }

plane { y, -0.6 pigment { rgb <0.6, 0.6, 0.55> } }

// three coloured lobes blending where they meet; the fourth takes the blob's texture
blob {
  threshold 0.5
  sphere { <-0.9, 0, 0>, 1.1, 1 pigment { rgb <1, 0.2, 0.1> } }
  sphere { <0.9, 0, 0>, 1.1, 1 pigment { rgb <0.1, 0.4, 1> } finish { phong 0.8 } }
  sphere { <0, 1, 0>, 1.0, strength 1 texture { pigment { rgb <0.2, 0.9, 0.2> } finish { specular 0.6 } } }
  sphere { <0, 0, -0.8>, 0.8, 0.8 }
  pigment { rgb <1, 0.9, 0.2> }
  finish { phong 0.3 }
  translate <-1.8, 0.4, 0.6>
  sturm
}

// components moved on their own: an ellipsoid, a rotated cylinder, a uniformly scaled
// sphere, a matrix; a striped component whose stripes move with it
blob {
  threshold 0.5
  sphere { <0, 0, 0>, 0.7, 1 scale <2, 0.7, 1> rotate <0, 0, 30> translate <0, 0.6, 0>
           pigment { rgb <0.9, 0.5, 1> } }
  cylinder { <0, 0, 0>, <0, 1.4, 0>, 0.4, 1 rotate <0, 0, -40> translate <0.5, 0.2, 0>
             pigment { gradient y color_map { [0 rgb <1, 0.6, 0.1>] [1 rgb <0.2, 0.2, 0.8>] } } }
  sphere { <0.4, 0, 0>, 0.5, 1 scale 1.4 translate <-0.9, 0, -0.2>
           pigment { checker rgb 1 rgb <0.1, 0.5, 0.3> scale 0.25 } }
  sphere { <0, 0, 0>, 0.6, 1 matrix <1, 0, 0, 0.4, 1, 0, 0, 0, 1, 0, 1.4, 0>
           pigment { rgb <0.3, 1, 0.9> } }
  hierarchy off
  rotate <0, -20, 0>
  translate <1.6, 0, 0.8>
}

// a blob whose components all have textures, moved as a whole after them
blob {
  threshold 0.55
  cylinder { <-0.8, 0, 0>, <0.8, 0, 0>, 0.5, 1 pigment { rgb <1, 1, 1> } }
  sphere { <-0.8, 0, 0>, 0.7, 1 pigment { rgb <1, 0.3, 0.6> } }
  sphere { <0.8, 0, 0>, 0.7, 1 pigment { rgb <0.3, 0.6, 1> } }
  rotate <0, 0, 15>
  scale 0.9
  translate <0, 0, -1.6>
}
