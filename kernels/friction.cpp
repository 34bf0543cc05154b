#include "kernels/avx512.hpp"  // first: see there
#include "kernels/friction.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "kernels/columns4.hpp"
#include "kernels/history.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/pair_kernel.hpp"

// The lanes of the rows' loop: eight where AVX-512 is there, else four (AVX2 with FMA),
// as lanes.hpp's (whose min image they share), or one.
#if defined(__AVX512F__)
#define GD_FRICTION_LANES 8
#elif defined(__AVX2__) && defined(__FMA__)
#define GD_FRICTION_LANES 4
#include <immintrin.h>
#else
#define GD_FRICTION_LANES 1  // one contact at a time
#endif

namespace gd {

namespace {

// LAMMPS's threshold for turning the history into the new contact plane: below it the
// out-of-plane part is rounding (pair_granular.cpp, EPSILON).
constexpr double kFrameEpsilon = 1e-10;

// The law is written once, below, in lanes.hpp's operators and masks: for one contact
// (double, bool masks) and for a vector of them (Lanes8 with bit masks, Lanes4 with
// all-ones lane masks). Each is one IEEE operation (this file is compiled without
// contraction), so the lanes give the scalar contact's bits.
using lanes::absolute, lanes::any, lanes::both, lanes::greater, lanes::less, lanes::none,
    lanes::nonzero, lanes::select, lanes::splat, lanes::sqrt;

#if GD_FRICTION_LANES == 4
// What the rows' loop needs of a lane type besides the law's operations.
using Lanes = lanes::Lanes4;
using lanes::load, lanes::store;
// Columns 0, 1, 2 of the rows base + stride ids[l], l = 0..3.
inline void columns(const double* base, std::size_t stride, const int* ids, Lanes out[3]) {
  load_columns4(base, stride, ids, out[0].v, out[1].v, out[2].v);
}
#endif

#if GD_FRICTION_LANES == 8
using Lanes = lanes::Lanes8;
using lanes::load, lanes::store;
// Columns 0, 1, 2 of the rows base + stride ids[l], l = 0..7: two 4x4 transposes.
inline void columns(const double* base, std::size_t stride, const int* ids, Lanes out[3]) {
  __m256d lo[3], hi[3];
  load_columns4(base, stride, ids, lo[0], lo[1], lo[2]);
  load_columns4(base, stride, ids + 4, hi[0], hi[1], hi[2]);
  for (int c = 0; c < 3; ++c) out[c].v = _mm512_insertf64x4(_mm512_castpd256_pd512(lo[c]), hi[c], 1);
}
#endif

template <class T>
inline T dot(const T a[3], const T b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
inline void cross(const T a[3], const T b[3], T out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// One contact in lanes T: the contact distance, the radii, separation, relative velocity
// and spins of its two sides.
template <class T>
struct LanePair {
  T dij, ai, aj;
  T d[3], dv[3];
  const T* wi;
  const T* wj;
};

// What law() gives: the force on i, its tangential part, the normal and the factors of
// the torques' lever arms.
template <class T>
struct LaneForce {
  T f[3], ft[3], n[3], li, lj;
};

// One contact (friction.hpp's equations), branch-free: the force on i and the lever arms'
// factors. Out of contact (r >= dij) it gives zeros and a zero history, and any NaN of
// the unused arithmetic is selected away. Returns the contact mask.
template <class T>
inline auto law(const ContactLaw& L, const LanePair<T>& c, T xi[3], bool update, T dt,
                LaneForce<T>& o) {
  const T dij = c.dij, zero = splat(0.0, dij);
  const T* d = c.d;
  const T* dv = c.dv;
  T* n = o.n;
  const T r2 = dot(d, d);
  const auto touching = less(r2, dij * dij);
  const T r = sqrt(r2);
  const T inv_r = splat(1.0, dij) / r;
  for (int k = 0; k < 3; ++k) n[k] = d[k] * inv_r;
  const T delta = dij - r;
  const T vn = dot(dv, n);
  const T fn = normal_force(L, delta, vn);
  const T wr[3] = {c.ai * c.wi[0] + c.aj * c.wj[0], c.ai * c.wi[1] + c.aj * c.wj[1],
                   c.ai * c.wi[2] + c.aj * c.wj[2]};
  T wxn[3];
  cross(wr, n, wxn);
  const T vt[3] = {dv[0] - vn * n[0] - wxn[0], dv[1] - vn * n[1] - wxn[1],
                   dv[2] - vn * n[2] - wxn[2]};
  const T f_slip = splat(L.mu, dij) * absolute(fn);
  const T kt = splat(L.kt, dij), gt = splat(L.gamma_t, dij);
  if (update) {
    const T out = dot(xi, n);
    const auto turn = greater(absolute(out) * kt, splat(kFrameEpsilon, dij) * f_slip);
    // The turned history keeps its length: a factor sqrt(|xi|^2 / |xi_in plane|^2), one
    // root and one division (LAMMPS takes two roots; the factor differs in the last bit).
    const T before2 = dot(xi, xi);
    T in_plane[3] = {xi[0] - out * n[0], xi[1] - out * n[1], xi[2] - out * n[2]};
    const T after2 = dot(in_plane, in_plane);
    const T keep = select(greater(after2, zero), sqrt(before2 / after2), zero);
    for (int k = 0; k < 3; ++k) xi[k] = select(turn, in_plane[k] * keep, xi[k]) + dt * vt[k];
  }
  T* ft = o.ft;
  for (int k = 0; k < 3; ++k) ft[k] = -kt * xi[k] - gt * vt[k];
  const T ft2 = dot(ft, ft);
  // Most contacts stick. Where every lane's |f_t|^2 is below f_slip^2 by a relative 1e-12
  // (far more than the few roundings between it and the test below) none of them can
  // slip, and the slip's root and divisions, the law's slowest instructions, are skipped:
  // the same bits as taking them.
  if (!none(greater(ft2, f_slip * f_slip * splat(1.0 - 1e-12, dij)))) {
    const T ft_mag = sqrt(ft2);
    // Slip: the spring reset to give the capped force; without history no tangential force.
    const auto slip = greater(ft_mag, f_slip);
    const auto held = nonzero(dot(xi, xi));
    const auto reset = both(slip, held);
    const T inv_kt = splat(-1.0 / L.kt, dij);
    const T scale = f_slip / ft_mag;
    for (int k = 0; k < 3; ++k) {
      // (LAMMPS divides each component by |f_t|: the same to the last bit or two.)
      const T capped = ft[k] * scale;
      xi[k] = select(reset, inv_kt * (capped + gt * vt[k]), xi[k]);
      ft[k] = select(slip, select(held, capped, zero), ft[k]);
    }
  }
  for (int k = 0; k < 3; ++k) {
    xi[k] = select(touching, xi[k], zero);
    ft[k] = select(touching, ft[k], zero);
    o.f[k] = select(touching, fn * n[k] + ft[k], zero);
  }
  // Torques -(a - delta / 2) n x f_t: the factors, to multiply n x f_t by.
  o.li = select(touching, -(c.ai - splat(0.5, dij) * delta), zero);
  o.lj = select(touching, -(c.aj - splat(0.5, dij) * delta), zero);
  return touching;
}

}  // namespace

void pack_spins(const Grains& g, Doubles& rows) {
  const int n = int(g.size());
  rows.resize(std::size_t(kSpinWidth) * (n + 1));
  double* out = rows.data();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    double* o = out + std::size_t(kSpinWidth) * i;
    o[0] = g.wx[i], o[1] = g.wy[i], o[2] = g.wz[i], o[3] = 0.0;
  }
  for (int c = 0; c < kSpinWidth; ++c) out[std::size_t(kSpinWidth) * n + c] = 0.0;
}

void unpack_spins(const Doubles& rows, Grains& g) {
  const int n = int(g.size());
  const double* in = rows.data();
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const double* r = in + std::size_t(kSpinWidth) * i;
    g.wx[i] = r[0], g.wy[i] = r[1], g.wz[i] = r[2];
  }
}

bool frictional_contact(const ContactLaw& law_, const ContactPair& c, double xi[3], HistoryStep step,
                        const ContactSums& out) {
  // Apart: what the law would give (a zero history, nothing added), without its roots and
  // divisions; the same test as the law's. Most of the bump list's entries are apart.
  if (!(dot(c.d, c.d) < c.dij * c.dij)) {
    xi[0] = xi[1] = xi[2] = 0.0;
    return false;
  }
  const LanePair<double> p{c.dij, c.i.radius, c.j.radius, {c.d[0], c.d[1], c.d[2]},
                           {c.dv[0], c.dv[1], c.dv[2]}, c.i.w, c.j.w};
  LaneForce<double> o;
  if (!law(law_, p, xi, step.update, step.dt, o)) return false;
  for (int k = 0; k < 3; ++k) out.f[k] += o.f[k];
  double nxf[3];
  cross(o.n, o.ft, nxf);
  for (int k = 0; out.ti && k < 3; ++k) out.ti[k] += o.li * nxf[k];
  for (int k = 0; out.tj && k < 3; ++k) out.tj[k] += o.lj * nxf[k];
  return true;
}

namespace {
// The pair histories a row loop reads and writes, and how it treats them.
struct RowHistory {
  double* xi;  // ContactHistory::pairs
  HistoryStep step;
};

// One grain's row, one contact at a time (the lanes' fallback, and the tail of a block):
// grain i's force and torque to its place in `out`.
void row_scalar(const ContactLaw& L, const RowsView& rows, const RowHistory& hist, GrainRange range,
                int i, const ChunkForces& out) {
  const int b = i / kGrainBlock, l = i % kGrainBlock;
  const double* p = rows.packed + std::size_t(kPackedWidth) * i;
  const double* wi = rows.spins + kSpinWidth * std::size_t(i);
  double f[3] = {0, 0, 0}, t[3] = {0, 0, 0};
  for (int k = rows.block_start[b]; k < rows.block_start[b + 1]; ++k) {
    const int j = rows.block_index[std::size_t(kGrainBlock) * k + l];
    if (j >= rows.n) continue;  // the padding's sentinel
    const double* q = rows.packed + std::size_t(kPackedWidth) * j;
    const LanePair<double> c{kGrainDiameter, kGrainRadius, kGrainRadius,
                             {rows.cyl.min_image(p[0] - q[0]), p[1] - q[1], p[2] - q[2]},
                             {p[4] - q[4], p[5] - q[5], p[6] - q[6]}, wi,
                             rows.spins + kSpinWidth * std::size_t(j)};
    double h[3];
    LaneForce<double> o;
    double* e = hist.xi + pair_history_offset(k, l);
    for (int m = 0; m < 3; ++m) h[m] = e[m * kGrainBlock];
    if (law(L, c, h, hist.step.update, hist.step.dt, o)) {
      double nxf[3];
      cross(o.n, o.ft, nxf);
      for (int m = 0; m < 3; ++m) f[m] += o.f[m], t[m] += o.li * nxf[m];
    }
    for (int m = 0; m < 3; ++m) e[m * kGrainBlock] = h[m];
  }
  const int o = i - range.first;
  out.fx[o] = f[0], out.fy[o] = f[1], out.fz[o] = f[2];
  out.tx[o] = t[0], out.ty[o] = t[1], out.tz[o] = t[2];
}
}  // namespace

#if GD_FRICTION_LANES > 1

// W grains of a block per vector (W = 8: the whole block; W = 4: its two halves in turn),
// slot by slot: per lane the operations of row_scalar(), so the same bits, the sums in the
// same order.
void friction_rows(const ContactLaw& L, const RowsView& rows, ContactHistory& h, HistoryStep step,
                   GrainRange range, const ChunkForces& out) {
  using V = Lanes;
  constexpr int W = GD_FRICTION_LANES;
  static_assert(W % 4 == 0 && kGrainBlock % W == 0, "lanes: whole fours of a block");
  const double *packed = rows.packed, *spins = rows.spins;
  const int* block_start = rows.block_start;
  double* xi = h.pairs.data();
  int* held = h.held.data();
  const RowHistory hist{xi, step};
  const V zero = splat(0.0, V{}), dij = splat(kGrainDiameter, zero);
  const V a = splat(kGrainRadius, zero), vdt = splat(step.dt, zero);
  // A local copy: the history stores below cannot alias it, so its 1 / length is hoisted.
  const Cylinder box = rows.cyl;
  for (int i0 = range.first; i0 < range.last; i0 += W) {
    const int b = i0 / kGrainBlock, l0 = i0 % kGrainBlock;
    if (i0 + W > range.last || i0 + W > rows.n) {  // a partial group: one grain at a time
      for (int i = i0; i < range.last; ++i) row_scalar(L, rows, hist, range, i, out);
      break;
    }
    int self[W];
    for (int q = 0; q < W; ++q) self[q] = i0 + q;
    V p[6], wi[3];
    columns(packed, kPackedWidth, self, p);
    columns(packed + 4, kPackedWidth, self, p + 3);
    columns(spins, kSpinWidth, self, wi);
    V f[3] = {zero, zero, zero}, t[3] = {zero, zero, zero};
    // Rows nearest first (NeighborList::build()): the contacts sit in the first slots;
    // beyond the last slot that had one (held, per four grains), the histories are 0 and
    // are left untouched.
    const int k0 = block_start[b];
    int reach = 0;
    for (int q = 0; q < W / 4; ++q) reach = std::max(reach, held[i0 / 4 + q]);
    const int held_end = k0 + std::min(reach, block_start[b + 1] - k0);
    int last_contact = k0 - 1;
    for (int k = k0; k < block_start[b + 1]; ++k) {
      const int* ids = rows.block_index + std::size_t(kGrainBlock) * k + l0;
      V q[6], wj[3];
      columns(packed, kPackedWidth, ids, q);
      LanePair<V> c{dij, a, a, {box.min_image(p[0] - q[0]), p[1] - q[1], p[2] - q[2]}, {}, wi, wj};
      double* e = xi + pair_history_offset(k, l0);
      // No lane in contact (the padding of short rows, pairs in the skin): no force, no
      // history (the law would give exactly these zeros).
      if (!any(less(dot(c.d, c.d), dij * dij))) {
        if (k < held_end)
          for (int m = 0; m < 3; ++m) store(e + m * kGrainBlock, zero);
        continue;
      }
      last_contact = k;
      columns(packed + 4, kPackedWidth, ids, q + 3);
      columns(spins, kSpinWidth, ids, wj);  // row n: the sentinel's 0
      for (int m = 0; m < 3; ++m) c.dv[m] = p[3 + m] - q[3 + m];
      V hk[3] = {load(e, zero), load(e + kGrainBlock, zero), load(e + 2 * kGrainBlock, zero)};
      LaneForce<V> o;
      law(L, c, hk, step.update, vdt, o);
      V nxf[3];
      cross(o.n, o.ft, nxf);
      for (int m = 0; m < 3; ++m) {
        f[m] = f[m] + o.f[m];
        t[m] = t[m] + o.li * nxf[m];
        store(e + m * kGrainBlock, hk[m]);
      }
    }
    for (int q = 0; q < W / 4; ++q) held[i0 / 4 + q] = last_contact + 1 - k0;
    double sums[6][W];
    for (int m = 0; m < 3; ++m) store(sums[m], f[m]), store(sums[3 + m], t[m]);
    for (int q = 0; q < W; ++q) {
      const int o = i0 + q - range.first;
      out.fx[o] = sums[0][q], out.fy[o] = sums[1][q], out.fz[o] = sums[2][q];
      out.tx[o] = sums[3][q], out.ty[o] = sums[4][q], out.tz[o] = sums[5][q];
    }
  }
}

#else

void friction_rows(const ContactLaw& L, const RowsView& rows, ContactHistory& h, HistoryStep step,
                   GrainRange range, const ChunkForces& out) {
  // Every slot is visited: h.held is not needed.
  for (int i = range.first; i < range.last; ++i) row_scalar(L, rows, {h.pairs.data(), step}, range, i, out);
}

#endif

}  // namespace gd
