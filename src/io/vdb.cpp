/* vdb.cpp: OpenVDB files read, filtered and converted to NanoVDB (see io/vdb.h). The only
 * C++ of the library: everything here is reached through vdb.h's C functions, and no
 * exception leaves them.
 */
#include <openvdb/openvdb.h>
#include <openvdb/io/File.h>
#include <nanovdb/util/NanoToOpenVDB.h>
#include <nanovdb/util/OpenToNanoVDB.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>
#include <string>
#include <vector>

/* nimbus's own symbols stay inside the library (OpenVDB's keep their visibility: hiding
 * them here breaks OpenVDB's grid registry). */
#pragma GCC visibility push(hidden)
extern "C" {
#include "core/error.h"
}
#include "io/vdb.h"

namespace {

using openvdb::Coord;
using openvdb::CoordBBox;

void init_once()
{
	static std::once_flag once;
	std::call_once(once, [] { openvdb::initialize(); });
}

/* A status thrown inside this file and turned into err at the C boundary. */
struct failure {
	int status;
	std::string message;
};

[[noreturn]] void fail(int status, const std::string &message) { throw failure{status, message}; }

/* Opens the file (NB_ERR_IO when it cannot be read at all; anything OpenVDB refuses is
 * NB_ERR_FORMAT). */
void open_file(openvdb::io::File &file, const char *path)
{
	FILE *f = std::fopen(path, "rb");
	if (!f)
		fail(NB_ERR_IO, std::string("cannot open '") + path + "': " + std::strerror(errno));
	std::fclose(f);
	try {
		file.open(false);
	} catch (const std::exception &e) {
		fail(NB_ERR_FORMAT, std::string("'") + path + "' is not a readable OpenVDB file (" +
					    e.what() + ")");
	}
}

std::string grid_list(const openvdb::GridPtrVecPtr &grids)
{
	std::string s;
	for (const auto &g : *grids)
		s += (s.empty() ? "" : ", ") + ("'" + g->getName() + "'");
	return s.empty() ? "none" : s;
}

bool is_float_type(const openvdb::GridBase &g)
{
	return g.isType<openvdb::FloatGrid>() || g.isType<openvdb::DoubleGrid>();
}

/* The grid's name among the file's metadata (NULL: a float grid named "density", else the
 * first float grid, else the first). "density" first because simulation caches hold several
 * float grids and list them in name order: Blender's Mantaflow cache starts with color_b. */
std::string pick_grid(openvdb::io::File &file, const char *path, const char *want)
{
	openvdb::GridPtrVecPtr meta = file.readAllGridMetadata();
	if (meta->empty())
		fail(NB_ERR_FORMAT, std::string("'") + path + "' holds no grids");
	if (want) {
		for (const auto &g : *meta)
			if (g->getName() == want)
				return want;
		fail(NB_ERR_INVALID, std::string("'") + path + "' has no grid '" + want +
					     "' (its grids: " + grid_list(meta) + ")");
	}
	for (const auto &g : *meta)
		if (is_float_type(*g) && g->getName() == "density")
			return g->getName();
	for (const auto &g : *meta)
		if (is_float_type(*g))
			return g->getName();
	return meta->front()->getName();
}

/* What to do when the OpenVDB library nimbus runs with lacks the file's compression codec
 * (OpenVDB built without Blosc says "Blosc decoding is not supported"; Blender's caches
 * are Blosc-compressed by default). */
std::string codec_hint(const char *what)
{
	const char *codec = std::strstr(what, "Blosc decoding is not supported")  ? "Blosc"
			    : std::strstr(what, "Zip decoding is not supported") ? "Zip"
										 : nullptr;
	if (!codec)
		return "";
	return std::string(": the OpenVDB library nimbus uses was built without ") + codec +
	       "; save the file uncompressed or with the other codec (in Blender: the fluid "
	       "domain's cache Compression setting)";
}

/* Every inactive value (voxels and tiles) set to the background, so that a value read
 * anywhere is the one the density sees. */
template <typename GridT> void normalise(GridT &g)
{
	const auto bg = g.background();
	for (auto it = g.tree().beginValueOff(); it; ++it)
		it.setValue(bg);
}

template <typename T> double comp(const T &v, int c) { return c == 0 ? double(v) : 0.0; }
double comp(const openvdb::Vec3s &v, int c) { return v[c]; }
template <typename T> void set_comp(T &v, int, double x) { v = T(x); }
void set_comp(openvdb::Vec3s &v, int c, double x) { v[c] = float(x); }

/* The taps of a separable filter (radius r), or none for laplace. */
std::vector<double> taps_of(const nb_volume_filter &f, int &r)
{
	std::vector<double> w;
	r = f.kind == NB_GRID_MEAN ? int(f.param) : f.kind == NB_GRID_GAUSSIAN ? int(std::ceil(3.0 * f.param)) : 1;
	if (f.kind == NB_GRID_LAPLACE)
		return w;
	double sum = 0.0;
	for (int t = -r; t <= r; t++) {
		w.push_back(f.kind == NB_GRID_MEAN ? 1.0 : std::exp(-double(t * t) / (2.0 * f.param * f.param)));
		sum += w.back();
	}
	for (double &x : w)
		x /= sum;
	return w;
}

/* One separable pass along axis a over the dense box of size n, neighbours clamped. */
void pass(const std::vector<double> &in, std::vector<double> &out, const int n[3], int a,
	  const std::vector<double> &w, int r)
{
	size_t stride[3] = {1, size_t(n[0]), size_t(n[0]) * size_t(n[1])};
	size_t idx = 0;
	for (int k = 0; k < n[2]; k++)
		for (int j = 0; j < n[1]; j++)
			for (int i = 0; i < n[0]; i++, idx++) {
				int c = a == 0 ? i : a == 1 ? j : k;
				size_t base = idx - size_t(c) * stride[a];
				double s = 0.0;
				for (int t = -r; t <= r; t++) {
					int q = std::min(std::max(c + t, 0), n[a] - 1);
					s += w[size_t(t + r)] * in[base + size_t(q) * stride[a]];
				}
				out[idx] = s;
			}
}

void laplace(const std::vector<double> &in, std::vector<double> &out, const int n[3], double s)
{
	size_t idx = 0;
	for (int k = 0; k < n[2]; k++)
		for (int j = 0; j < n[1]; j++)
			for (int i = 0; i < n[0]; i++, idx++) {
				int p[3] = {i, j, k};
				double sum = 0.0;
				for (int t = 0; t < 6; t++) {
					int q[3] = {i, j, k};
					q[t / 2] = std::min(std::max(p[t / 2] + (t % 2 ? 1 : -1), 0), n[t / 2] - 1);
					sum += in[(size_t(q[2]) * size_t(n[1]) + size_t(q[1])) * size_t(n[0]) + size_t(q[0])];
				}
				out[idx] = in[idx] - s * (sum - 6.0 * in[idx]);
			}
}

/* Filter f on the active voxels of g, leaf by leaf: each leaf's block of voxels, widened by
 * the filter's radius, is read from a copy of g (the background beyond its active voxels;
 * dense data clamps the neighbours into its box) and filtered as a small dense array. */
template <typename GridT> void filter(GridT &g, const nb_volume_filter &f, const CoordBBox *data_box)
{
	int r;
	std::vector<double> w = taps_of(f, r);
	g.tree().voxelizeActiveTiles();
	typename GridT::Ptr src = g.deepCopy();
	auto acc = src->getConstAccessor();
	const int ncomp = openvdb::VecTraits<typename GridT::ValueType>::Size;
	const int side = 8 + 2 * r;
	const int n[3] = {side, side, side};
	size_t count = size_t(side) * size_t(side) * size_t(side);
	std::vector<double> a(count), b(count);
	std::vector<std::vector<double>> res;
	res.resize(size_t(ncomp));
	for (auto leaf = g.tree().beginLeaf(); leaf; ++leaf) {
		Coord o = leaf->origin().offsetBy(-r);
		for (int c = 0; c < ncomp; c++) {
			size_t idx = 0;
			for (int k = 0; k < side; k++)
				for (int j = 0; j < side; j++)
					for (int i = 0; i < side; i++) {
						Coord q = o.offsetBy(i, j, k);
						if (data_box)
							q = Coord::maxComponent(Coord::minComponent(q, data_box->max()), data_box->min());
						a[idx++] = comp(acc.getValue(q), c);
					}
			if (f.kind == NB_GRID_LAPLACE) {
				laplace(a, b, n, f.param);
			} else {
				pass(a, b, n, 0, w, r);
				pass(b, a, n, 1, w, r);
				pass(a, b, n, 2, w, r);
			}
			res[size_t(c)] = b;
		}
		for (auto it = leaf->beginValueOn(); it; ++it) {
			Coord q = it.getCoord() - o;
			size_t idx = (size_t(q[2]) * size_t(side) + size_t(q[1])) * size_t(side) + size_t(q[0]);
			typename GridT::ValueType v = it.getValue();
			for (int c = 0; c < ncomp; c++)
				set_comp(v, c, res[size_t(c)][idx]);
			it.setValue(v);
		}
	}
}

/* The NanoVDB form of g, with min/max statistics on every node, into a malloc'd buffer. */
template <typename GridT>
void to_nano(GridT &g, const nb_volume_filter *filters, int n_filters, const CoordBBox *data_box,
	     void **buf, size_t *size)
{
	normalise(g);
	for (int i = 0; i < n_filters; i++)
		filter(g, filters[i], data_box);
	auto handle = nanovdb::openToNanoVDB<nanovdb::HostBuffer>(g, nanovdb::StatsMode::All,
								 nanovdb::ChecksumMode::Disable, 0);
	size_t n = (handle.size() + 31) / 32 * 32;
	void *p = std::aligned_alloc(32, n);
	if (!p)
		throw std::bad_alloc();
	std::memset(p, 0, n);
	std::memcpy(p, handle.data(), handle.size());
	*buf = p;
	*size = handle.size();
}

/* Runs body, turning every exception into err. */
template <typename F> int guarded(struct nb_error *err, const char *path, F body)
{
	try {
		init_once();
		body();
		return NB_OK;
	} catch (const failure &f) {
		return nb_error_set(err, f.status, "%s", f.message.c_str());
	} catch (const std::bad_alloc &) {
		return nb_error_set(err, NB_ERR_NOMEM, "out of memory reading '%s'", path ? path : "volume");
	} catch (const std::exception &e) {
		return nb_error_set(err, NB_ERR_FORMAT, "'%s': %s", path ? path : "volume", e.what());
	}
}

} // namespace

int nb_vdb_read(const char *path, const char *grid, const struct nb_volume_filter *filters,
		int n_filters, void **buf, size_t *size, struct nb_error *err)
{
	*buf = nullptr;
	return guarded(err, path, [&] {
		openvdb::io::File file(path);
		open_file(file, path);
		std::string name = pick_grid(file, path, grid);
		openvdb::GridBase::Ptr base;
		try {
			base = file.readGrid(name);
		} catch (const std::exception &e) {
			fail(NB_ERR_FORMAT, std::string("'") + path + "': grid '" + name +
						    "' cannot be read (" + e.what() + ")" + codec_hint(e.what()));
		}
		if (!base->transform().baseMap()->isLinear())
			fail(NB_ERR_FORMAT, std::string("'") + path + "': grid '" + name +
						    "' has a non-linear (frustum) transform");
		if (auto f = openvdb::gridPtrCast<openvdb::FloatGrid>(base)) {
			to_nano(*f, filters, n_filters, nullptr, buf, size);
		} else if (auto d = openvdb::gridPtrCast<openvdb::DoubleGrid>(base)) {
			openvdb::FloatGrid g(std::make_shared<openvdb::FloatTree>(d->tree()));
			g.setTransform(d->transform().copy());
			g.setName(name);
			to_nano(g, filters, n_filters, nullptr, buf, size);
		} else if (auto v = openvdb::gridPtrCast<openvdb::Vec3SGrid>(base)) {
			to_nano(*v, filters, n_filters, nullptr, buf, size);
		} else if (auto vd = openvdb::gridPtrCast<openvdb::Vec3DGrid>(base)) {
			openvdb::Vec3SGrid g(std::make_shared<openvdb::Vec3STree>(
				vd->tree(), openvdb::Vec3s(vd->background()), openvdb::TopologyCopy()));
			auto from = vd->getConstAccessor();
			for (auto it = g.tree().beginValueOn(); it; ++it)
				it.setValue(openvdb::Vec3s(from.getValue(it.getCoord())));
			g.setTransform(vd->transform().copy());
			g.setName(name);
			to_nano(g, filters, n_filters, nullptr, buf, size);
		} else {
			fail(NB_ERR_FORMAT, std::string("'") + path + "': grid '" + name + "' holds " +
						    base->valueType() +
						    " values (nimbus takes float, double, half and vec3 grids)");
		}
		file.close();
	});
}

int nb_vdb_from_dense(const float *v, int ncomp, int nx, int ny, int nz, const double m[12],
		      double background, const struct nb_volume_filter *filters, int n_filters,
		      void **buf, size_t *size, struct nb_error *err)
{
	*buf = nullptr;
	return guarded(err, nullptr, [&] {
		/* OpenVDB multiplies row vectors: world = ijk * M, translation in row 3. */
		openvdb::Mat4d M = openvdb::Mat4d::identity();
		for (int r = 0; r < 3; r++) {
			for (int c = 0; c < 3; c++)
				M(c, r) = m[4 * r + c];
			M(3, r) = m[4 * r + 3];
		}
		auto xf = openvdb::math::Transform::createLinearTransform(M);
		CoordBBox box(Coord(0, 0, 0), Coord(nx - 1, ny - 1, nz - 1));
		const float bg = float(background);
		size_t idx = 0;
		if (ncomp == 1) {
			openvdb::FloatGrid g(bg);
			auto acc = g.getAccessor();
			for (int k = 0; k < nz; k++)
				for (int j = 0; j < ny; j++)
					for (int i = 0; i < nx; i++, idx++)
						if (v[idx] != bg)
							acc.setValue(Coord(i, j, k), v[idx]);
			g.setTransform(xf);
			to_nano(g, filters, n_filters, &box, buf, size);
		} else {
			openvdb::Vec3SGrid g(openvdb::Vec3s(bg, bg, bg));
			auto acc = g.getAccessor();
			for (int k = 0; k < nz; k++)
				for (int j = 0; j < ny; j++)
					for (int i = 0; i < nx; i++, idx++) {
						const float *p = v + 3 * idx;
						if (p[0] != bg || p[1] != bg || p[2] != bg)
							acc.setValue(Coord(i, j, k), openvdb::Vec3s(p[0], p[1], p[2]));
					}
			g.setTransform(xf);
			to_nano(g, filters, n_filters, &box, buf, size);
		}
	});
}

int nb_vdb_grid_names(const char *path, char ***names, int *n, struct nb_error *err)
{
	*names = nullptr;
	*n = 0;
	return guarded(err, path, [&] {
		openvdb::io::File file(path);
		open_file(file, path);
		openvdb::GridPtrVecPtr meta = file.readAllGridMetadata();
		size_t bytes = meta->size() * sizeof(char *);
		for (const auto &g : *meta)
			bytes += g->getName().size() + 1;
		char **out = static_cast<char **>(std::malloc(bytes ? bytes : 1));
		if (!out)
			throw std::bad_alloc();
		char *s = reinterpret_cast<char *>(out + meta->size());
		for (size_t i = 0; i < meta->size(); i++) {
			const std::string &name = (*meta)[i]->getName();
			std::memcpy(s, name.c_str(), name.size() + 1);
			out[i] = s;
			s += name.size() + 1;
		}
		*names = out;
		*n = int(meta->size());
		file.close();
	});
}

int nb_vdb_write(const char *path, const void *buf, size_t size, const char *name,
		 struct nb_error *err)
{
	return guarded(err, path, [&] {
		nanovdb::HostBuffer hb = nanovdb::HostBuffer::create(size);
		std::memcpy(hb.data(), buf, size);
		nanovdb::GridHandle<nanovdb::HostBuffer> handle(std::move(hb));
		openvdb::GridPtrVec grids;
		grids.push_back(nanovdb::nanoToOpenVDB(handle));
		/* NanoVDB 10.0.1's nanoToOpenVDB calls the const Mat4::transpose() and drops its
		 * result, so the grid it returns has the transposed 3x3 map: the transform is
		 * set again here from the NanoVDB map (index to world for column vectors). */
		const nanovdb::Map &map = reinterpret_cast<const nanovdb::GridData *>(handle.data())->mMap;
		openvdb::Mat4d M = openvdb::Mat4d::identity();
		for (int r = 0; r < 3; r++) {
			for (int c = 0; c < 3; c++)
				M(c, r) = map.mMatD[3 * r + c];
			M(3, r) = map.mVecD[r];
		}
		grids.back()->setTransform(openvdb::math::Transform::createLinearTransform(M));
		if (name)
			grids.back()->setName(name);
		FILE *f = std::fopen(path, "wb");
		if (!f)
			fail(NB_ERR_IO, std::string("cannot write '") + path + "': " + std::strerror(errno));
		std::fclose(f);
		openvdb::io::File(path).write(grids);
	});
}

#pragma GCC visibility pop
