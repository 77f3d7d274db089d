/* mkvdb: writes the small OpenVDB files test_volume reads, with known values, into the
 * folder given (tests/mkvdb DIR):
 *   linear.vdb  float "density" = 1 + i/4 + j/2 - k/8 on [-4, 19]^3, voxel 0.5, offset (1, 2, 3)
 *   quad.vdb    float "density" = (i - 3)^2 / 4 on [-6, 20] x [-4, 4]^2, unit voxels
 *   affine.vdb  float "density": voxel (2, 3, 4) = 7 alone, the affine map of affine_m below
 *   types.vdb   density (float), temperature (double), flame (float saved as half),
 *               velocity (vec3s), veld (vec3d), count (int32), mask (bool) on [0, 7]^3
 *   sparse.vdb  float "smoke", background 0.1: random voxels in three clusters far apart and
 *               an active 16^3 tile, for the bounds tests
 *   tiles.vdb   float "density", background 0.25: random voxels in [-20, 27]^3, an active
 *               16^3 region of 1.5 at [8, 23]^3 (leaf-sized tiles) and an active 128^3 tile
 *               of 0.75 at [128, 255]^3; vec3s "velocity", background (0, 0.5, 0): random
 *               vectors in [-12, 11]^3 and an active 8^3 tile of (1, -2, 2) at [16, 23]^3 -
 *               for the block table (test_volume)
 *   named.vdb   count (int32), color_b (float, 0.25), density (float, 1) at voxel (1, 1, 1);
 *   nodensity.vdb  count (int32), heat (double, 2), smoke (float, 0.5): the default grid
 *   blob.vdb, blob.df3  one smooth 8-bit blob on 32^3 voxels, the same values (raw / 255)
 *               in both; the vdb placed on [-1, 1)^3 (voxel 2/32, offset -1), as
 *               `scale 2 translate -1` places the df3 file (test_volume_scene.sh)
 */
#include <openvdb/openvdb.h>

#include <cstdio>
#include <random>
#include <string>

/* Index to world, row-major 3x4 (test_volume.c holds the same numbers). */
static const double affine_m[12] = {0.4, -0.6, 0.1, 10.0, 0.3, 0.8, -0.2, -5.0, 0.05, 0.1, 1.5, 3.0};

static openvdb::math::Transform::Ptr affine()
{
	openvdb::Mat4d M = openvdb::Mat4d::identity();
	for (int r = 0; r < 3; r++) {
		for (int c = 0; c < 3; c++)
			M(c, r) = affine_m[4 * r + c];
		M(3, r) = affine_m[4 * r + 3];
	}
	return openvdb::math::Transform::createLinearTransform(M);
}

template <typename G> static void write(const std::string &path, std::vector<typename G::Ptr> grids)
{
	openvdb::GridPtrVec v(grids.begin(), grids.end());
	openvdb::io::File(path).write(v);
}

static int blob(const std::string &dir)
{
	const int n = 32;
	std::vector<unsigned char> df3 = {0, n, 0, n, 0, n};
	auto g = openvdb::FloatGrid::create(0.0f);
	g->setName("density");
	g->setTransform(openvdb::math::Transform::createLinearTransform(2.0 / n));
	g->transform().postTranslate(openvdb::Vec3d(-1, -1, -1));
	auto acc = g->getAccessor();
	for (int k = 0; k < n; k++)
		for (int j = 0; j < n; j++)
			for (int i = 0; i < n; i++) {
				/* off-centre and stretched, so a misplaced copy shows */
				double x = (i - 11.0) / 8, y = (j - 17.0) / 11, z = (k - 15.0) / 9;
				double r2 = x * x + y * y + z * z;
				int raw = r2 < 1 ? int(255 * (1 - r2) * (1 - r2) + 0.5) : 0;
				df3.push_back((unsigned char)raw);
				if (raw)
					acc.setValue(openvdb::Coord(i, j, k), float(raw / 255.0));
			}
	write<openvdb::FloatGrid>(dir + "/blob.vdb", {g});
	FILE *f = std::fopen((dir + "/blob.df3").c_str(), "wb");
	if (!f || std::fwrite(df3.data(), 1, df3.size(), f) != df3.size())
		return 1;
	return std::fclose(f) != 0;
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		std::fprintf(stderr, "usage: mkvdb DIR\n");
		return 2;
	}
	std::string dir = argv[1];
	openvdb::initialize();
	using openvdb::Coord;

	auto lin = openvdb::FloatGrid::create(0.0f);
	lin->setName("density");
	lin->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
	lin->transform().postTranslate(openvdb::Vec3d(1, 2, 3));
	auto la = lin->getAccessor();
	for (int i = -4; i <= 19; i++)
		for (int j = -4; j <= 19; j++)
			for (int k = -4; k <= 19; k++)
				la.setValue(Coord(i, j, k), 1.0f + i / 4.0f + j / 2.0f - k / 8.0f);
	write<openvdb::FloatGrid>(dir + "/linear.vdb", {lin});

	auto quad = openvdb::FloatGrid::create(0.0f);
	quad->setName("density");
	auto qa = quad->getAccessor();
	for (int i = -6; i <= 20; i++)
		for (int j = -4; j <= 4; j++)
			for (int k = -4; k <= 4; k++)
				qa.setValue(Coord(i, j, k), float((i - 3) * (i - 3)) / 4.0f);
	write<openvdb::FloatGrid>(dir + "/quad.vdb", {quad});

	auto aff = openvdb::FloatGrid::create(0.0f);
	aff->setName("density");
	aff->setTransform(affine());
	aff->getAccessor().setValue(Coord(2, 3, 4), 7.0f);
	write<openvdb::FloatGrid>(dir + "/affine.vdb", {aff});

	auto den = openvdb::FloatGrid::create(0.0f);
	auto tem = openvdb::DoubleGrid::create(0.0);
	auto fla = openvdb::FloatGrid::create(0.0f);
	auto vel = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
	auto veld = openvdb::Vec3DGrid::create(openvdb::Vec3d(0.0));
	auto cnt = openvdb::Int32Grid::create(0);
	auto msk = openvdb::BoolGrid::create(false);
	den->setName("density"), tem->setName("temperature"), fla->setName("flame");
	vel->setName("velocity"), veld->setName("veld"), cnt->setName("count"), msk->setName("mask");
	fla->setSaveFloatAsHalf(true);
	for (int i = 0; i < 8; i++)
		for (int j = 0; j < 8; j++)
			for (int k = 0; k < 8; k++) {
				Coord q(i, j, k);
				den->tree().setValue(q, float(i + j + k));
				tem->tree().setValue(q, 0.5 * i + 1e-9);
				fla->tree().setValue(q, 0.25f * float(k));
				vel->tree().setValue(q, openvdb::Vec3s(float(i), float(-j), float(2 * k)));
				veld->tree().setValue(q, openvdb::Vec3d(i, j, k));
				cnt->tree().setValue(q, i);
				msk->tree().setValue(q, true);
			}
	openvdb::GridPtrVec all = {tem, den, fla, vel, veld, cnt, msk};
	openvdb::io::File(dir + "/types.vdb").write(all);

	auto sp = openvdb::FloatGrid::create(0.1f);
	sp->setName("smoke");
	std::mt19937 rng(14);
	std::uniform_real_distribution<float> val(0.0f, 2.0f);
	std::uniform_int_distribution<int> off(0, 23);
	const int centre[3][3] = {{0, 0, 0}, {-300, 50, 1000}, {4500, -20, 7}};
	for (const auto &c : centre)
		for (int n = 0; n < 3000; n++)
			sp->tree().setValue(Coord(c[0] + off(rng), c[1] + off(rng), c[2] + off(rng)), val(rng));
	sp->tree().fill(openvdb::CoordBBox(Coord(64, 64, 64), Coord(79, 79, 79)), 1.5f, true);
	write<openvdb::FloatGrid>(dir + "/sparse.vdb", {sp});

	auto ti = openvdb::FloatGrid::create(0.25f);
	ti->setName("density");
	std::uniform_int_distribution<int> cube(-20, 27);
	for (int n = 0; n < 20000; n++)
		ti->tree().setValue(Coord(cube(rng), cube(rng), cube(rng)), val(rng));
	ti->tree().fill(openvdb::CoordBBox(Coord(8, 8, 8), Coord(23, 23, 23)), 1.5f, true);
	ti->tree().fill(openvdb::CoordBBox(Coord(128, 128, 128), Coord(255, 255, 255)), 0.75f, true);
	auto tv = openvdb::Vec3SGrid::create(openvdb::Vec3s(0, 0.5f, 0));
	tv->setName("velocity");
	std::uniform_int_distribution<int> small(-12, 11);
	for (int n = 0; n < 5000; n++)
		tv->tree().setValue(Coord(small(rng), small(rng), small(rng)),
				     openvdb::Vec3s(val(rng) - 1, val(rng) - 1, val(rng) - 1));
	tv->tree().fill(openvdb::CoordBBox(Coord(16, 16, 16), Coord(23, 23, 23)), openvdb::Vec3s(1, -2, 2), true);
	openvdb::GridPtrVec tg = {ti, tv};
	openvdb::io::File(dir + "/tiles.vdb").write(tg);

	/* OpenVDB lists a file's grids by name, whatever order they were written in */
	auto nc = openvdb::Int32Grid::create(0);
	auto nb = openvdb::FloatGrid::create(0.0f);
	auto nd = openvdb::FloatGrid::create(0.0f);
	auto nh = openvdb::DoubleGrid::create(0.0);
	auto ns = openvdb::FloatGrid::create(0.0f);
	nc->setName("count"), nb->setName("color_b"), nd->setName("density"), nh->setName("heat");
	ns->setName("smoke");
	nc->tree().setValue(Coord(1, 1, 1), 3), nb->tree().setValue(Coord(1, 1, 1), 0.25f);
	nd->tree().setValue(Coord(1, 1, 1), 1.0f), nh->tree().setValue(Coord(1, 1, 1), 2.0);
	ns->tree().setValue(Coord(1, 1, 1), 0.5f);
	openvdb::GridPtrVec ng = {nd, nb, nc};
	openvdb::io::File(dir + "/named.vdb").write(ng);
	openvdb::GridPtrVec nn = {ns, nh, nc};
	openvdb::io::File(dir + "/nodensity.vdb").write(nn);
	return blob(dir);
}
