#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0.6, 0.9, -4.5> look_at 0 angle 38 }
background { rgb 0 }
// blob.pov: one blob, from blob.df3 (POV-Ray's df3, placed by scale and translate) or,
// with --declare VDB=1, from blob.vdb (the same voxels, placed by the file's own transform);
// VDB=2 reaches it through a density tree, VDB=3 moves it by one voxel (test_volume_scene.sh).
#declare Dens = density {
#ifdef (VDB)
  #if (VDB = 1)
    density_file vdb "blob.vdb" interpolate 1
  #elseif (VDB = 2)
    multiply { density_file vdb "blob.vdb" grid "density" interpolate 1, 1 }
  #else
    density_file vdb "blob.vdb" interpolate 1 translate <0.0625, 0, 0>
  #end
#else
  density_file df3 "blob.df3" interpolate 1 scale 2 translate -1
#end
}
box { -1.2, 1.2 hollow pigment { rgbt 1 }
  interior { media { emission <1, 0.8, 0.5> * 3 method 3 intervals 1 samples 60 density { Dens } } } }
