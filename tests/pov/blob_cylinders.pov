// blob_cylinders.pov: cylinder components (with their hemispherical ends) in a blob with
// sphere components, a negative cylinder cutting a groove, a blob written in the old
// `component strength, radius, <centre>` syntax, and a cylinder component along a
// slanted axis.
// Features: blob, cylinder components (strength keyword given and left out), hemispherical
// ends, negative cylinder, `component` (old syntax), sphere components, shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 4, -8> look_at <0, 0.6, 0> angle 50 }
background { rgb <0.12, 0.12, 0.18> }
light_source { <-5, 9, -7> rgb 1 }
light_source { <6, 4, -6> rgb 0.3 shadowless }

plane { y, -0.5 pigment { checker rgb <0.75, 0.7, 0.6> rgb <0.4, 0.38, 0.35> } }

// a bone: one cylinder and four spheres at its ends
blob {
  threshold 0.5
  cylinder { <-1.6, 0, 0>, <1.6, 0, 0>, 0.6, 1 }
  sphere { <-1.7, 0, -0.3>, 0.7, 1 }
  sphere { <-1.7, 0, 0.3>, 0.7, 1 }
  sphere { <1.7, 0, -0.3>, 0.7, strength 1 }
  sphere { <1.7, 0, 0.3>, 0.7, strength 1 }
  pigment { rgb <0.95, 0.9, 0.75> }
  finish { phong 0.3 }
  rotate <0, -20, 0>
  translate <-1.2, 0.2, 1.4>
}

// a letter H of cylinders, the crossbar grooved by a negative cylinder
blob {
  threshold 0.4
  cylinder { <-0.7, 0, 0>, <-0.7, 2, 0>, 0.45, strength 1 }
  cylinder { <0.7, 0, 0>, <0.7, 2, 0>, 0.45, 1 }
  cylinder { <-0.7, 1, 0>, <0.7, 1, 0>, 0.45, 1 }
  cylinder { <-1, 1.2, -0.4>, <1, 1.2, -0.4>, 0.25, -1 }
  pigment { rgb <0.9, 0.3, 0.25> }
  finish { phong 0.5 }
  rotate <0, 25, 0>
  translate <2, -0.2, 1.2>
}

// the old syntax: component strength, radius, centre
blob {
  threshold 0.6
  component 1, 0.8, <-0.4, 0, 0>
  component 1, 0.8, <0.4, 0, 0>
  component 1, 0.7, <0, 0.55, 0>
  component -0.5, 0.5, <0, 0.2, -0.6>
  pigment { rgb <0.35, 0.6, 1> }
  finish { phong 0.5 }
  translate <-0.2, 0.1, -1.3>
}

// a slanted cylinder, alone: a capsule whose ends are the hemispheres
blob {
  threshold 0.3
  cylinder { <-0.5, 0, 0>, <0.6, 1.2, 0.5>, 0.5, 1 }
  pigment { rgb <0.6, 0.9, 0.5> }
  finish { specular 0.4 }
  translate <1.6, 0.2, -1.2>
}
