/* pavement_tri.c: POV-Ray 3.7's `pavement` pattern with number_of_sides 3 (polyiamonds)
 * and 6 (polyhexes) (docs/povray-behaviour.md, "pavement"). Both cut the x-z plane into
 * equilateral triangles of side 1 with one side along x; a hexagon is six of them. The
 * triangles are grouped into stones, one periodic arrangement per `pattern` value, and
 * the value rises from 0 inside a stone to 1 on the lines between stones, with
 * `interior`, `exterior` (triangles only) and `form` shaping the corners.
 *
 * Triangle (t, r) lies in row r (r * H <= z <= (r + 1) * H, H the height sqrt(3)/2); it
 * points up when t - r is even, with its base on x in [t/2, t/2 + 1], and down otherwise.
 * Every triangle is evaluated in the frame of an up triangle with corners A (0, 0),
 * B (1, 0), C (1/2, H); a down triangle's frame is turned half a turn about its centre.
 * In that frame its sides are numbered 0 (A-C), 1 (B-C) and 2 (A-B), and the medians cut
 * it into three kites, one about each corner.
 *
 * What each triangle draws is a `struct tri_kind`, measured from POV-Ray's own output
 * (docs/povray-behaviour.md says how). An arrangement is a period block of w x h
 * triangles, one letter each naming a kind ('a' the first), rows from r = 0 up separated
 * by spaces; the block repeats every w triangles along a row and, every h rows, moves
 * `shift` triangles along. */
#include <math.h>

#include "pattern/pattern_int.h"

enum { CORNER_A = 1, CORNER_B = 2, CORNER_C = 4 };

struct tri_kind {
	unsigned char sides;   /* bit k: side k is a line between stones */
	unsigned char corners; /* CORNER_*: where `interior` draws a corner */
	/* For the kites about A, B and C: the corner (0 A, 1 B, 2 C) a `form` bend is
	 * drawn about, or -1 for none. */
	signed char bend[3];
};

struct tri_layout {
	unsigned char w, h, shift;
	const char *cells;
};

/* The triangle kinds of the polyiamond pavements, then their arrangements. */
static const struct tri_kind iamonds_kinds[] = {
	{7, 0, {-1, -1, -1}}, /* a */
	{6, 0, {2, -1, 0}}, /* b */
	{5, 0, {-1, -1, 1}}, /* c */
	{4, 4, {2, 2, -1}}, /* d */
	{6, 0, {-1, -1, 0}}, /* e */
	{4, 4, {2, -1, -1}}, /* f */
	{1, 2, {1, -1, 1}}, /* g */
	{3, 0, {-1, 0, -1}}, /* h */
	{5, 0, {-1, -1, -1}}, /* i */
	{0, 7, {-1, -1, -1}}, /* j */
	{6, 0, {-1, -1, -1}}, /* k */
	{3, 0, {-1, -1, -1}}, /* l */
	{4, 4, {-1, 2, -1}}, /* m */
	{4, 4, {-1, -1, -1}}, /* n */
	{6, 0, {2, -1, -1}}, /* o */
	{2, 1, {-1, 0, 0}}, /* p */
	{3, 0, {1, -1, -1}}, /* q */
	{5, 0, {-1, 2, -1}}, /* r */
	{1, 2, {-1, -1, 1}}, /* s */
	{2, 1, {-1, -1, 0}}, /* t */
	{1, 0, {1, -1, 1}}, /* u */
	{4, 0, {2, 2, -1}}, /* v */
	{2, 0, {-1, 0, 0}}, /* w */
};

static const struct tri_layout iamonds[] = {
	/* 1 triangle */
	{2, 1, 1, "aa"}, /* 1 */
	/* 2 triangles */
	{2, 1, 1, "bb"}, /* 1 */
	/* 3 triangles */
	{6, 1, 3, "cdeedc"}, /* 1 */
	/* 4 triangles */
	{4, 1, 3, "eeff"}, /* 1 */
	{4, 1, 3, "gdeh"}, /* 2 */
	{4, 2, 2, "ijkl ilkj"}, /* 3 */
	/* 5 triangles */
	{10, 1, 5, "cmnfeefnmc"}, /* 1 */
	{10, 1, 5, "cmmggmmchh"}, /* 2 */
	{10, 1, 5, "oedggdeopp"}, /* 3 */
	{10, 1, 7, "ijmcllcmji"}, /* 4 */
	/* 6 triangles */
	{6, 1, 1, "cmnnmc"}, /* 1 */
	{6, 1, 1, "qpfnmc"}, /* 2 */
	{6, 1, 3, "lefjmc"}, /* 3 */
	{6, 2, 4, "cmnjkl nmclkj"}, /* 4 */
	{6, 2, 4, "ijmcrs isrcmj"}, /* 5 */
	{6, 2, 0, "rscmms rsmmcs"}, /* 6 */
	{4, 3, 1, "cmmg poop gmmc"}, /* 7 */
	{4, 3, 1, "ijmc otto cmji"}, /* 8 */
	{6, 2, 4, "ijkeds isdekj"}, /* 9 */
	{6, 1, 1, "cdttdc"}, /* 10 */
	{6, 1, 3, "ijkkji"}, /* 11 */
	{6, 1, 3, "uvwwvu"}, /* 12 */
};

/* The same for the polyhex pavements. */
static const struct tri_kind hexes_kinds[] = {
	{1, 0, {1, -1, 1}}, /* a */
	{4, 0, {2, 2, -1}}, /* b */
	{2, 0, {-1, 0, 0}}, /* c */
	{2, 0, {-1, -1, 0}}, /* d */
	{4, 0, {2, -1, -1}}, /* e */
	{0, 5, {-1, -1, -1}}, /* f */
	{1, 0, {1, -1, -1}}, /* g */
	{0, 3, {-1, -1, -1}}, /* h */
	{2, 0, {-1, 0, -1}}, /* i */
	{4, 0, {-1, 2, -1}}, /* j */
	{0, 4, {-1, -1, -1}}, /* k */
	{0, 2, {-1, -1, -1}}, /* l */
	{0, 1, {-1, -1, -1}}, /* m */
	{1, 0, {-1, -1, 1}}, /* n */
	{4, 0, {-1, -1, -1}}, /* o */
	{0, 6, {-1, -1, -1}}, /* p */
	{0, 0, {-1, -1, -1}}, /* q */
	{2, 0, {-1, -1, -1}}, /* r */
	{1, 0, {-1, -1, -1}}, /* s */
};

static const struct tri_layout hexes_layouts[] = {
	/* 1 hexagon */
	{6, 1, 3, "abccba"}, /* 1 */
	/* 2 hexagons */
	{6, 2, 0, "abddba ceffec"}, /* 1 */
	/* 3 hexagons */
	{6, 6, 0, "abccba cbaghi ghiihg ihgghi ghiihg ihgabc"}, /* 1 */
	{18, 2, 12, "abddbaajkllggllkja cekmmicbnnbcimmkec"}, /* 2 */
	{18, 1, 9, "abddbnnbcceffoppja"}, /* 3 */
	/* 4 hexagons */
	{6, 8, 0, "abccba cbaghi ghiihg ihgghi ghiihg ihgghi ghiihg ihgabc"}, /* 1 */
	{12, 2, 6, "ajklqmkecdbn kjanbdcekmql"}, /* 2 */
	{12, 2, 0, "ajppoffoppja cbnnbddbnnbc"}, /* 3 */
	{24, 1, 3, "abcihgghiihgghrceffecdba"}, /* 4 */
	{24, 2, 6, "abdceffecrhgajppjanbcihs pjaghrceffecdbashicbnajp"}, /* 5 */
	{24, 2, 6, "abcrhgghrcbagllkjaajkllg cekmmiihgghiimmkeccbnnbc"}, /* 6 */
	{12, 2, 6, "abcdbashrcbn poffecihgajp"}, /* 7 */
	/* 5 hexagons */
	{6, 10, 0,
	 "abccba cbaghi ghiihg ihgghi ghiihg ihgghi ghiihg ihgghi ghii"
	 "hg ihgabc"}, /* 1 */
	{30, 1, 3, "fecdbaabcihgghiihgghiihgghrcef"}, /* 2 */
	{6, 10, 0,
	 "abddba cekmmi ajkllg cbashi ghiihg ihgghi ghiihg ihsabc gllk"
	 "ja immkec"}, /* 3 */
	{6, 10, 0,
	 "abcrhg cekmmi ajkllg cbashi ghiihg ihsabc gllkja immkec ghrc"
	 "ba ihgghi"}, /* 4 */
	{30, 1, 3, "fecrhgghicbaabcihgghiihgghrcef"}, /* 5 */
	{6, 10, 0,
	 "abddba cekmmi glqqlg immkec ghrcba ihgghi abcrhg cekmmi glqq"
	 "lg immkec"}, /* 6 */
	{6, 10, 0,
	 "ajkllg cbnnbc gllkja imqqmi glqqlg immkec abddba cekmmi glqq"
	 "lg imqqmi"}, /* 7 */
	{60, 1, 9, "fecdbaabddbaabdceffecimmkecrhggllkjashiihsajkllgghrcekmmicef"}, /* 8 */
	{30, 2, 24, "foppjnajppjashiihgabcrhgabdcef cbnnjppjashiihgghiceffecdbnabd"}, /* 9 */
	{30, 2, 6, "abddbanbddbnabcrhgghrcbanbddbn poffecceffoppoffecihgghiceffop"}, /* 10 */
	{30, 2, 24, "abddbaglqqlsabdcbnnbcdbaslqqlg cekmmiimmkoppjaajppokmmiimmkec"}, /* 11 */
	{30, 1, 21, "nbcdbagllkokmmiimmkokllgabdcbn"}, /* 12 */
	{30, 2, 18, "ajppjaghrcbnnbcrhgajppjanbddbn pjashiihsajppoffeccbnnbcceffop"}, /* 13 */
	{30, 1, 27, "abccbaghiihsajppjnnjppjashiihg"}, /* 14 */
	{30, 1, 27, "nbccbaghiihgghiihsajppjnnjppja"}, /* 15 */
	{30, 2, 24, "ajppokmmicbashiihsabcimmkoppja dbanjkllgghiihggllkjnabdcbnnbc"}, /* 16 */
	{30, 2, 12, "keddekmmiihsabcdbaabdcbashiimm ceffokllggllkoffecdbaghiihgabd"}, /* 17 */
	{30, 2, 24, "nbddbnabdcbashiihgghiihsabcdba ceffoppjaghiihgghiihgajppoffec"}, /* 18 */
	{30, 2, 18, "shicbashrcbaabcrhsabcihsabddba ihgghiihgghiceffoppjaajppoffec"}, /* 19 */
	{6, 10, 0,
	 "abddba cekmmi ajklls pjanjp shicba ihgghi abcihs pjnajp sllk"
	 "ja immkec"}, /* 20 */
	{30, 1, 27, "nbccbaghiihsajppjashiihsajppja"}, /* 21 */
	{30, 2, 24, "abdcbnnbcdbashrcbaghiihgabcrhs pjaajppoffecihgghiihgghiceffop"}, /* 22 */
};


/* Where each number_of_tiles starts in iamonds[] and hexes[], and how many it has. */
static const unsigned char iamond_first[6] = {0, 1, 2, 3, 6, 10};
static const unsigned char iamond_count[6] = {1, 1, 1, 3, 4, 12};
static const unsigned char hex_first[5] = {0, 1, 2, 5, 12};
static const unsigned char hex_count[5] = {1, 1, 3, 7, 22};

#define SQRT3 1.7320508075688772935
#define HEIGHT (SQRT3 / 2)

static const double corner_x[3] = {0.0, 1.0, 0.5}, corner_z[3] = {0.0, 0.0, HEIGHT};

static long floor_div(long a, long b)
{
	long q = a / b;
	return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

/* The point's triangle (*t, *r) and its place (*x, *z) in that triangle's frame. The
 * plane is first cut into strips of two rows and unit squares, as POV-Ray does, so that
 * points on the lines fall on the same side as in POV-Ray. */
static void locate(nb_vec3 q, long *t, long *r, double *x, double *z)
{
	double fx = floor(q.x), fz = floor(q.z / SQRT3);
	double u = q.x - fx, v = q.z - SQRT3 * fz;
	long tt = 2 * (long)fx, rr = 2 * (long)fz;
	if (v > HEIGHT) { /* the upper row of the strip, shifted by half a side */
		v -= HEIGHT;
		rr++;
		if (u > 0.5) { u -= 0.5; tt++; }
		else { u += 0.5; tt--; }
	}
	if (u == 0.0 || v / u > SQRT3) { /* the down triangle left of the up one */
		v = HEIGHT - v;
		u = 0.5 - u;
		tt--;
	} else if (u == 1.0 || v / (1.0 - u) > SQRT3) { /* the one right of it */
		v = HEIGHT - v;
		u = 1.5 - u;
		tt++;
	}
	*t = tt, *r = rr, *x = u, *z = v;
}

static const struct tri_kind *kind_at(const struct tri_layout *a, const struct tri_kind *kinds,
				      long t, long r)
{
	long q = floor_div(r, a->h);
	long row = r - q * a->h;
	long col = t - (long)a->shift * q;
	col -= a->w * floor_div(col, a->w);
	return &kinds[a->cells[row * (a->w + 1) + col] - 'a'];
}

/* The kite (0 A, 1 B, 2 C) the point lies in, or -1 on a median. sa and sb are twice the
 * projections of the point from A and from B onto the sides towards C. */
static int kite(double x, double sa, double sb)
{
	if (sa > 1 && sb > 1) return 2;
	if (sa < 1 && x < 0.5) return 0;
	if (x > 0.5 && sb < 1) return 1;
	return -1;
}

/* The projection of the point from corner `from` onto the unit side towards corner `to`. */
static double along(int from, int to, double x, double z)
{
	return (x - corner_x[from]) * (corner_x[to] - corner_x[from]) +
	       (z - corner_z[from]) * (corner_z[to] - corner_z[from]);
}

/* `interior` at corner k: a small corner piece where a line ends. */
static double inner_corner(int interior, int k, int in_kite, double x, double z)
{
	int o1 = (k + 1) % 3, o2 = (k + 2) % 3;
	switch (interior) {
	case 2: /* round: the distance to the corner */
		return 1.0 - 3.0 * hypot(x - corner_x[k], z - corner_z[k]);
	case 1: /* bevelled, inside the corner's kite only */
		if (!in_kite)
			return 0.0;
		return 1.0 - 3.0 * fmax(along(k, o1, x, z), along(k, o2, x, z));
	default: { /* sharp: the distance from the corner along its altitude */
		double alt = (k == 2) ? HEIGHT - z
				      : (SQRT3 * fabs(x - corner_x[k]) + z) / 2;
		return 1.0 - 2.0 * SQRT3 * alt;
	}
	}
}

/* `exterior` at corner k, where the lines along both sides at k meet; -1 off its area. */
static double outer_corner(int exterior, int k, const double *side, double x, double z)
{
	double cx = x - 0.5, cz = z - HEIGHT / 3; /* from the triangle's centre */
	if (exterior == 2) {
		double sa = x + SQRT3 * z, sb = 1 - x + SQRT3 * z;
		int in = (k == 2) ? (sa >= 1 && sb >= 1) : (k == 1) ? (sb <= 1 && x >= 0.5)
								    : (sa <= 1 && x <= 0.5);
		return in ? fmin(1.0, 2.0 * SQRT3 * hypot(cx, cz)) : -1.0;
	}
	static const int side_a[3] = {0, 1, 0}, side_b[3] = {2, 2, 1};
	if (side[side_a[k]] < 0 || side[side_b[k]] < 0)
		return -1.0;
	/* bevelled: across the corner, through the centre, parallel to the far side */
	double d = (k == 2) ? 2.0 * SQRT3 * fabs(cz)
		 : (k == 1) ? SQRT3 * fabs(SQRT3 * cx - cz) : SQRT3 * fabs(SQRT3 * cx + cz);
	return fmin(1.0, d);
}

/* `form` in the kite about corner k, bent around corner c. */
static double bend(int form, int k, int c, double x, double z)
{
	if (form == 2)
		return fmin(fmax(2.0 * SQRT3 * hypot(x - corner_x[c], z - corner_z[c]) - 2.0, 0.0),
			    1.0);
	return fmin(2.0 * (2.0 * along(c, k, x, z) - 1.0), 1.0);
}

static double kind_value(const struct nb_pattern *pat, const struct tri_kind *kd, int hexes,
			 double x, double z)
{
	int interior = pat->u.pavement.interior % 3, exterior = pat->u.pavement.exterior % 3;
	int form = pat->u.pavement.form % 3;
	double sa = x + SQRT3 * z, sb = 1 - x + SQRT3 * z;
	int kt = kite(x, sa, sb);
	if (form && kt >= 0 && kd->bend[kt] >= 0)
		return bend(form, kt, kd->bend[kt], x, z);
	/* Each side's line: 1 on the side, falling to 0 at the inscribed circle's centre. */
	double side[3] = {
		1.0 - SQRT3 * fabs(SQRT3 * x - z), 1.0 - SQRT3 * fabs(SQRT3 * (1.0 - x) - z),
		1.0 - 2.0 * SQRT3 * z
	};
	double v = 0.0;
	for (int k = 0; k < 3; k++)
		if (kd->sides & (1 << k))
			v = fmax(v, side[k]);
	for (int k = 0; k < 3; k++)
		if (kd->corners & (1 << k))
			v = fmax(v, inner_corner(interior, k, kt == k, x, z));
	if (hexes || !exterior)
		return v;
	/* Where two lines meet, the corner replaces the value (C first, then B, then A). */
	static const int order[3] = {2, 1, 0}, need[3] = {5, 6, 3};
	for (int i = 0; i < 3; i++) {
		int k = order[i];
		if ((kd->sides & need[k]) != need[k])
			continue;
		double c = outer_corner(exterior, k, side, x, z);
		if (c >= 0)
			v = c;
	}
	return v;
}

static const struct tri_layout *layout(const struct nb_pattern *pat, int hexes)
{
	int t = pat->u.pavement.tiles, n = pat->u.pavement.pattern;
	int max = hexes ? 5 : 6;
	if (t < 1 || t > max)
		t = 1;
	const unsigned char *count = hexes ? hex_count : iamond_count;
	if (n < 1 || n > count[t - 1])
		n = 1;
	return hexes ? &hexes_layouts[hex_first[t - 1] + n - 1]
		     : &iamonds[iamond_first[t - 1] + n - 1];
}

double nb_pattern_pavement_tri(const struct nb_pattern *pat, nb_vec3 q)
{
	int hexes = pat->u.pavement.sides == 6;
	long t, r;
	double x, z;
	locate(q, &t, &r, &x, &z);
	const struct tri_kind *kd =
		kind_at(layout(pat, hexes), hexes ? hexes_kinds : iamonds_kinds, t, r);
	return kind_value(pat, kd, hexes, x, z);
}
