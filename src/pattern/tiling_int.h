/* tiling_int.h: the tilings kept outside tiling.c (docs/povray-behaviour.md, "tiling"). */
#ifndef NB_PATTERN_TILING_INT_H
#define NB_PATTERN_TILING_INT_H

/* Tilings 13, 14, 16, 17 and 19 to 24 (tiling_archi.c): the value at (x, z). */
double nb_tiling_archimedean(int n, double x, double z);

/* Tilings 25 (P1: pentagons, stars, boats, diamonds), 26 (P2: kites and darts) and 27 (P3:
 * rhombs), Penrose tilings centred on the origin (penrose.c). */
double nb_tiling_penrose(int n, double x, double z);

#endif
