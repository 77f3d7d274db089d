// prism rays lying in face planes: the orthographic camera of interior/atten2.pov puts the
// centres of pixel columns 39, 75, 111 and 147 on the faces x = -27, -3, 21 and 45 (to the
// last bit or exactly), along the prisms' back faces and through their apex edges. The top
// prisms are not CSG children: POV-Ray's single-precision box test drops those columns
// (0 * inf is a NaN). The bottom ones are members of a union kept whole whose box is wider,
// so their tangent hits at the corners and the apex count.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <0, 0, -100> right 80 * 4/3 * x up 80 * y look_at <0, 0, 0> }
plane { -z, -20 pigment { checker rgb <1, 1, 0> rgb <0, 0.6, 0> scale 4 }
  finish { ambient 0.2 diffuse 0.8 } }
light_source { <10000, 10000, -10000> rgb 1 }
#declare Prism = prism { -0.5, 0.5, 4 <-1, -0.3>, <1, 0>, <-1, 0.3>, <-1, -0.3> scale 12 }
#declare Red = texture { pigment { rgb <1, 0.1, 0.1> } finish { ambient 0.6 diffuse 0.4 } }
#declare Glass = material {
  texture { pigment { rgbt <1, 1, 1, 0.9> } finish { ambient 0 diffuse 0 phong 1 phong_size 200 } }
  interior { ior 1.5 fade_distance 5 fade_power 1 } }
object { Prism translate <-15, 30, 0> texture { Red } }
object { Prism translate <33, 30, 0> material { Glass } }
union {
  object { Prism translate <-15, -10, 0> texture { Red } }
  object { Prism translate <33, -10, 0> material { Glass } }
  sphere { <-70, -35, 0>, 1 texture { Red } }
  sphere { <70, -35, 0>, 1 texture { Red } }
  split_union off
}
