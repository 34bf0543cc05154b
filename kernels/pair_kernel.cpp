#include "kernels/avx512.hpp"
#include "kernels/pair_kernel.hpp"

#include "kernels/columns.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/row_loop.hpp"

#include <algorithm>

namespace gd {

void size_packed(Doubles& packed, std::size_t n) {
  if (packed.size() == packed_doubles(n)) return;
  packed.resize(packed_doubles(n));
  double* o = packed.data() + kPackedWidth * n;
  for (int c = 0; c < kPackedWidth; ++c) o[c] = 0.0;
  o[1] = 1e6;  // y: a million radii away
}

void pack_state(const Grains& g, Doubles& packed) {
  const int n = int(g.size());
  size_packed(packed, n);
  double* __restrict out = packed.data();
  const double* __restrict x = g.x.data();
  const double* __restrict y = g.y.data();
  const double* __restrict z = g.z.data();
  const double* __restrict vx = g.vx.data();
  const double* __restrict vy = g.vy.data();
  const double* __restrict vz = g.vz.data();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    double* o = out + std::size_t(kPackedWidth) * i;
    o[0] = x[i], o[1] = y[i], o[2] = z[i], o[3] = 0.0;
    o[4] = vx[i], o[5] = vy[i], o[6] = vz[i], o[7] = 0.0;
  }
}

void unpack_state(const Doubles& packed, Grains& g) {
  const int n = int(g.size());
  const double* __restrict in = packed.data();
  double* __restrict x = g.x.data();
  double* __restrict y = g.y.data();
  double* __restrict z = g.z.data();
  double* __restrict vx = g.vx.data();
  double* __restrict vy = g.vy.data();
  double* __restrict vz = g.vz.data();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const double* r = in + std::size_t(kPackedWidth) * i;
    x[i] = r[0], y[i] = r[1], z[i] = r[2];
    vx[i] = r[4], vy[i] = r[5], vz[i] = r[6];
  }
}

namespace {
// The frictionless contact model of the row loop (row_loop.hpp): both rows whole, the
// normal force of contact.hpp (contact_scale()), summed by fused multiply-adds in slot
// order.
template <class V>
struct NormalRows {
  RowJob job;
  explicit NormalRows(const RowJob& j) : job(j) {}
  struct Group {
    GrainColumns<V> a;
    V sx, sy, sz;
  };
  Group open(const int* self) const {
    const V zero = lanes::splat(0.0, V{});
    return {load_grains<V>(job.rows.packed, self), zero, zero, zero};
  }
  void contact(Group& g, int /*k*/, const int* ids) const {
    using lanes::sub;
    const GrainColumns<V> b = load_grains<V>(job.rows.packed, ids);
    const V d[3] = {job.rows.cyl.min_image(sub(g.a.x[0], b.x[0])), sub(g.a.x[1], b.x[1]),
                    sub(g.a.x[2], b.x[2])};
    const V dv[3] = {sub(g.a.v[0], b.v[0]), sub(g.a.v[1], b.v[1]), sub(g.a.v[2], b.v[2])};
    const V s = contact_scale(job.law, lanes::splat(kGrainDiameter, V{}), d, dv);
    g.sx = lanes::fmadd(s, d[0], g.sx);
    g.sy = lanes::fmadd(s, d[1], g.sy);
    g.sz = lanes::fmadd(s, d[2], g.sz);
  }
  void close(const Group& g, int i0) const {
    const int o = i0 - job.range.first;
    lanes::store(job.out.fx + o, g.sx);
    lanes::store(job.out.fy + o, g.sy);
    lanes::store(job.out.fz + o, g.sz);
  }
};

// Grain i of kick_kick_drift_rows() (k = i - range.first), as close_pass()'s kick and
// kick_drift() write it.
inline double kick_kick_drift_row(const DriftRows& d, const ChunkForces& f, int i, int k) {
  const double* a = d.cur + std::size_t(kPackedWidth) * i;
  double* o = d.next + std::size_t(kPackedWidth) * i;
  const double h = d.h, dt = d.dt;
  double vx = a[4], vy = a[5], vz = a[6];
  vx += h * f.fx[k];
  vy += h * f.fy[k];
  vz += h * f.fz[k];
  vx += h * f.fx[k];
  vy += h * f.fy[k];
  vz += h * f.fz[k];
  double x = a[0], y = a[1], z = a[2];
  x += dt * vx;
  y += dt * vy;
  z += dt * vz;
  o[0] = x, o[1] = y, o[2] = z, o[3] = 0.0;
  o[4] = vx, o[5] = vy, o[6] = vz, o[7] = 0.0;
  return squared(x - d.x0[i], y - d.y0[i], z - d.z0[i]);
}

// The scalar grains of kick_kick_drift_rows() from grain `from` on.
inline double kick_kick_drift_tail(const DriftRows& d, const ChunkForces& f, GrainRange r, int from) {
  double w = 0.0;
  for (int i = from; i < r.last; ++i) w = std::max(w, kick_kick_drift_row(d, f, i, i - r.first));
  return w;
}
}  // namespace

#if defined(__AVX512F__)

const char* pair_kernel_isa() { return "avx512"; }


double kick_kick_drift_rows(const DriftRows& rows, const ChunkForces& f, GrainRange range) {
  // Local copies: the vector stores may alias anything (__m512d), so fields read through
  // the references would be loaded again after each of them.
  const DriftRows d = rows;
  const __m512d vh = _mm512_set1_pd(d.h), vdt = _mm512_set1_pd(d.dt);
  const double *fx = f.fx, *fy = f.fy, *fz = f.fz, *x0 = d.x0, *y0 = d.y0, *z0 = d.z0;
  const int first = range.first;
  __m512d worst = _mm512_setzero_pd();
  int i = first;
  for (; i + kGrainBlock <= range.last; i += kGrainBlock) {
    const double* a = d.cur + std::size_t(kPackedWidth) * i;
    __m512d r[8];
    for (int l = 0; l < 8; ++l) r[l] = _mm512_load_pd(a + kPackedWidth * l);
    transpose8(r);  // r[c] = column c of the eight rows
    const int k = i - first;
    const __m512d fk[3] = {_mm512_load_pd(fx + k), _mm512_load_pd(fy + k), _mm512_load_pd(fz + k)};
    __m512d d2 = _mm512_setzero_pd();
    for (int c = 0; c < 3; ++c) {
      r[4 + c] = _mm512_fmadd_pd(vh, fk[c], r[4 + c]);
      r[4 + c] = _mm512_fmadd_pd(vh, fk[c], r[4 + c]);
      r[c] = _mm512_fmadd_pd(vdt, r[4 + c], r[c]);
    }
    const __m512d dx = _mm512_sub_pd(r[0], _mm512_loadu_pd(x0 + i));
    const __m512d dy = _mm512_sub_pd(r[1], _mm512_loadu_pd(y0 + i));
    const __m512d dz = _mm512_sub_pd(r[2], _mm512_loadu_pd(z0 + i));
    d2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
    worst = _mm512_max_pd(worst, d2);
    transpose8(r);  // back to rows; columns 3 and 7 stay the rows' zeros
    double* o = d.next + std::size_t(kPackedWidth) * i;
    if (d.stream) {
      for (int l = 0; l < 8; ++l) _mm512_stream_pd(o + kPackedWidth * l, r[l]);
    } else {
      for (int l = 0; l < 8; ++l) _mm512_store_pd(o + kPackedWidth * l, r[l]);
    }
  }
  // Non-temporal stores are weakly ordered: done before whatever publishes the pass.
  if (d.stream) _mm_sfence();
  return std::max(_mm512_reduce_max_pd(worst), kick_kick_drift_tail(d, f, range, i));
}

#else

double kick_kick_drift_rows(const DriftRows& d, const ChunkForces& f, GrainRange range) {
  return kick_kick_drift_tail(d, f, range, range.first);  // no streaming without AVX-512
}

#if defined(__AVX2__) && defined(__FMA__)
const char* pair_kernel_isa() { return "avx2"; }
#else
const char* pair_kernel_isa() { return "portable"; }
#endif  // AVX2

#endif

void full_block_forces(const ContactLaw& law, const RowsView& rows, GrainRange range,
                       const ChunkForces& out) {
  row_loop<NormalRows>(law, rows, range, out);
}

}  // namespace gd
