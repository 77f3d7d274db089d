// lights.pov: dusk in a courtyard. Low parallel light from the left throws long shadows;
// two warm lamps near the ground fade with distance (one with fade_power 1, one with 2);
// a shadowless blue fill light; a sphere marked no_shadow casts no shadow at all.
// Features: parallel light with point_at, point lights with fade_distance/fade_power,
// shadowless, no_shadow, global ambient_light.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.6, 0.7, 1.0> }

camera {
  location <0, 5, -9>
  look_at <0, 0.8, 0>
  angle 50
}

background { rgb <0.10, 0.12, 0.25> }

// setting sun: parallel rays from the left, well above everything in the scene
light_source {
  <-30, 12, 10> rgb <1.0, 0.75, 0.5>
  parallel
  point_at <0, 0, 0>
}

// two lamps close to the ground; fade_power 1 spreads, fade_power 2 falls off quickly
light_source {
  <-2.2, 0.6, -1.5> rgb <1.0, 0.8, 0.45>
  fade_distance 0.8
  fade_power 1
}
light_source {
  <2.6, 0.6, -1.2> rgb <1.0, 0.8, 0.45>
  fade_distance 0.8
  fade_power 2
}

// soft fill from the sky: lights everything, casts nothing
light_source { <0, 20, -20> rgb <0.10, 0.12, 0.25> shadowless }

plane {
  y, 0
  pigment { checker rgb <0.55, 0.5, 0.45> rgb <0.45, 0.42, 0.4> scale 1.5 }
  finish { ambient 0.05 diffuse 0.75 }
}

#declare Stone = texture { pigment { rgb <0.8, 0.78, 0.72> } finish { ambient 0.05 diffuse 0.8 } }

// a row of pillars catches the sun and drops long shadows to the right
#declare I = 0;
#while (I < 4)
  cylinder { <-3.6 + I * 1.8, 0, 2.6>, <-3.6 + I * 1.8, 2.2, 2.6>, 0.22 texture { Stone } }
  #declare I = I + 1;
#end
box { <-4.2, 2.2, 2.25>, <2.2, 2.5, 2.95> texture { Stone } }

sphere { <-0.6, 0.55, -0.3>, 0.55 texture { Stone } }
sphere {
  <0.9, 0.55, -0.1>, 0.55
  texture { pigment { rgb <0.6, 0.85, 0.7> } finish { ambient 0.05 diffuse 0.8 } }
  no_shadow
}
box { <-0.3, 0, -0.3>, <0.3, 0.5, 0.3> rotate y*20 translate <-2.6, 0, 0.2> texture { Stone } }
