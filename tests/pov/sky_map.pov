// sky_sphere with a gradient pigment_map over skies.inc's P_Cloud4 (as S_Cloud2 has it; copied
// here because skies.inc's declared sky_spheres do not parse yet), rotated, behind a
// transparent sphere (the sky seen through filter) and in a mirror.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#declare P_Cloud4 =
pigment {
    wrinkles
    turbulence 0.1
    lambda 2.2
    omega 0.707
    color_map {
        [0.20 SkyBlue * 0.85 ]
        [0.50 White ]
        [1.00 Gray70 ]
    }
    scale <0.5, 0.15, 1>
}
camera { location <0, 1.5, -6> look_at <0, 2.5, 0> angle 70 }
light_source { <-30, 50, -40> rgb 1 }
sky_sphere {
    pigment {
        gradient y
        pigment_map {
            [0.00 rgb <0.847, 0.749, 0.847> ]
            [0.10 SkyBlue ]
            [0.20 P_Cloud4 ]
        }
    }
    rotate <10, 0, 5>
}
sphere { <-1.2, 1, 0>, 1 pigment { rgb 0.3 } finish { reflection 0.8 } }
sphere { <1.2, 1.5, -1>, 0.8 pigment { rgbf <1, 0.8, 0.6, 0.7> } }
plane { y, 0 pigment { checker rgb <0.5, 0.6, 0.4> rgb <0.3, 0.4, 0.2> } }
