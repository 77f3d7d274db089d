// mesh_camera distribution type 0: four meshes of one face per pixel (a grid in the plane
// z = -10, shifted by a quarter pixel each), averaged (4 rays per pixel); the location's z
// moves the origins along the face normals and direction.z < 0 turns the rays round.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#local W = 4;
#local H = W * image_height / image_width;
#local dx = W / image_width;
#local dy = H / image_height;
#declare Grid = mesh {
  #local r = 0;
  #while (r < image_height)
    #local c = 0;
    #local y0 = H - 2 * dy - r * dy;
    #while (c < image_width)
      #local x0 = c * dx;
      triangle { <x0, y0, 0>, <x0 + dx, y0, 0>, <x0 + dx, y0 + dy, 0> }
      #local c = c + 1;
    #end
    #local r = r + 1;
  #end
}
camera {
  mesh_camera {
    4 0
    mesh { Grid translate <-W / 2 - dx / 4, -H / 2 - dy / 4, -10> }
    mesh { Grid translate <-W / 2 + dx / 4, -H / 2 - dy / 4, -10> }
    mesh { Grid translate <-W / 2 - dx / 4, -H / 2 + dy / 4, -10> }
    mesh { Grid translate <-W / 2 + dx / 4, -H / 2 + dy / 4, -10> }
  }
  location <0, 0, 0.5>
  direction <0, 0, -1>
}
light_source { <2, 4, -3> color rgb 1 }
sphere { 0, 1 pigment { checker color rgb <1, 0.4, 0.2> color rgb 0.9 scale 0.25 } }
plane { z, 2 pigment { color rgb <0.3, 0.4, 0.8> } }
