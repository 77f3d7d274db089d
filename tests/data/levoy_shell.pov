// levoy_shell.pov: an emitter ball (falloff (1 - r^2)^2) shown as Levoy's isosurface shell
// at the value 0.5 (radius sqrt(1 - sqrt(0.5)) = 0.541), emission only, orthographic, so
// the shell is a ring 27 pixels from the centre at 120x120; tests/test_levoy_render.sh
// checks ring, centre and outside. POV-Ray (the #else branch) renders nothing.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x * 2.4 up y * 2.4 }
background { rgb 0 }
sphere {
  0, 1.05 pigment { rgbt 1 } hollow
  interior { media {
    emission 1
    method 3 intervals 1 samples 40, 40
    density {
#ifdef (nimbus_version)
      emitter { sphere { <0, 0, 0>, 1 strength 1 } }
      levoy_isosurface { value 0.5 width 2 step 0.02 color rgb <1, 0.8, 0.5> }
#else
      rgb 0
#end
    }
  } }
}
