#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0.6, 0.9, -4.5> look_at 0 angle 38 }
background { rgb 0 }
// files.pov: the blob of blob.pov from each kind of volume file nimbus reads
// (test_volume_files.sh; tests/data/volume/make_files.py writes them). KIND 0 is the df3
// reference; 1 raw uint8, 2 raw big-endian uint16, 3 NIfTI float32, 4 NIfTI int16 scaled
// to 1000 v - 500 with its map, 5 an OpenVDB vec3 grid as colour, 6 its reference (the df3
// through a colour map to <v, v/2, 0>).
#ifndef (KIND) #declare KIND = 0; #end
#declare Dens = density {
#switch (KIND)
  #case (1) density_file raw "blob.raw" <32, 32, 32> type uint8 interpolate 1 scale 2 translate -1 #break
  #case (2) density_file raw "blob_be.raw" <32, 32, 32> type uint16 big_endian interpolate 1 scale 2 translate -1 #break
  #case (3) density_file nifti "blob.nii" interpolate 1 #break
  #case (4) density_file nifti "blob_hu.nii.gz" interpolate 1 color_map { [-500 rgb 0] [500 rgb 1] } #break
  #case (5) density_file vdb "blob_rgb.vdb" grid "color" interpolate 1 #break
  #case (6) density_file df3 "blob.df3" interpolate 1 scale 2 translate -1 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } #break
  #else density_file df3 "blob.df3" interpolate 1 scale 2 translate -1
#end
}
box { -0.99, 0.99 hollow pigment { rgbt 1 }
  interior { media { emission <1, 0.8, 0.5> * 3 method 3 intervals 1 samples 60 density { Dens } } } }
