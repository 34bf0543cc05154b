#include "avx512.hpp"  // first: see there
#include "friction.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "columns4.hpp"
#include "history.hpp"
#include "neighbor_list.hpp"
#include "pair_kernel.hpp"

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

// One contact (friction.hpp's equations), branch-free: the force on i and the lever arms'
// factors. Out of contact (r >= dij) it gives zeros and a zero history, and any NaN of
// the unused arithmetic is selected away. Returns the contact mask.
template <class T>
inline auto law(const ContactLaw& L, T dij, T ai, T aj, const T d[3], const T dv[3],
                const T wi[3], const T wj[3], T xi[3], bool update, T dt, T f[3], T ft[3],
                T n[3], T& li, T& lj) {
  const T zero = splat(0.0, dij);
  const T r2 = dot(d, d);
  const auto touching = less(r2, dij * dij);
  const T r = sqrt(r2);
  const T inv_r = splat(1.0, dij) / r;
  for (int c = 0; c < 3; ++c) n[c] = d[c] * inv_r;
  const T delta = dij - r;
  const T vn = dot(dv, n);
  const T fn = normal_force(L, delta, vn);
  const T wr[3] = {ai * wi[0] + aj * wj[0], ai * wi[1] + aj * wj[1], ai * wi[2] + aj * wj[2]};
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
    for (int c = 0; c < 3; ++c) xi[c] = select(turn, in_plane[c] * keep, xi[c]) + dt * vt[c];
  }
  for (int c = 0; c < 3; ++c) ft[c] = -kt * xi[c] - gt * vt[c];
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
    for (int c = 0; c < 3; ++c) {
      // (LAMMPS divides each component by |f_t|: the same to the last bit or two.)
      const T capped = ft[c] * scale;
      xi[c] = select(reset, inv_kt * (capped + gt * vt[c]), xi[c]);
      ft[c] = select(slip, select(held, capped, zero), ft[c]);
    }
  }
  for (int c = 0; c < 3; ++c) {
    xi[c] = select(touching, xi[c], zero);
    ft[c] = select(touching, ft[c], zero);
    f[c] = select(touching, fn * n[c] + ft[c], zero);
  }
  // Torques -(a - delta / 2) n x f_t: the factors, to multiply n x f_t by.
  li = select(touching, -(ai - splat(0.5, dij) * delta), zero);
  lj = select(touching, -(aj - splat(0.5, dij) * delta), zero);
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

bool frictional_contact(const ContactLaw& law_, double dij, const SpinSide& a, const SpinSide& b,
                        const double d[3], const double dv[3], double xi[3], bool update,
                        double dt, double f[3], double* ti, double* tj) {
  // Apart: what the law would give (a zero history, nothing added), without its roots and
  // divisions; the same test as the law's. Most of the bump list's entries are apart.
  if (!(dot(d, d) < dij * dij)) {
    xi[0] = xi[1] = xi[2] = 0.0;
    return false;
  }
  double fc[3], ft[3], nrm[3], li, lj;
  const bool touching = law<double>(law_, dij, a.radius, b.radius, d, dv, a.w, b.w, xi, update, dt,
                                    fc, ft, nrm, li, lj);
  if (!touching) return false;
  for (int c = 0; c < 3; ++c) f[c] += fc[c];
  double nxf[3];
  cross(nrm, ft, nxf);
  for (int c = 0; ti && c < 3; ++c) ti[c] += li * nxf[c];
  for (int c = 0; tj && c < 3; ++c) tj[c] += lj * nxf[c];
  return true;
}

namespace {
// One grain's row, one contact at a time (the lanes' fallback, and the tail of a block).
void row_scalar(const ContactLaw& L, const Cylinder& cyl, const double* packed, const double* spins,
                const int* block_start, const int* block_index, int n, int i, double* xi,
                bool update, double dt, double f[3], double t[3]) {
  const int b = i / kGrainBlock, l = i % kGrainBlock;
  const double* p = packed + std::size_t(kPackedWidth) * i;
  const double* wi = spins + kSpinWidth * std::size_t(i);
  f[0] = f[1] = f[2] = t[0] = t[1] = t[2] = 0.0;
  for (int k = block_start[b]; k < block_start[b + 1]; ++k) {
    const int j = block_index[std::size_t(kGrainBlock) * k + l];
    if (j >= n) continue;  // the padding's sentinel
    const double* q = packed + std::size_t(kPackedWidth) * j;
    const double d[3] = {cyl.min_image(p[0] - q[0]), p[1] - q[1], p[2] - q[2]};
    const double dv[3] = {p[4] - q[4], p[5] - q[5], p[6] - q[6]};
    const double* wj = spins + kSpinWidth * std::size_t(j);
    double h[3], fc[3], ft[3], nrm[3], li, lj;
    double* e = xi + pair_history_offset(k, l);
    for (int c = 0; c < 3; ++c) h[c] = e[c * kGrainBlock];
    if (law<double>(L, kGrainDiameter, kGrainRadius, kGrainRadius, d, dv, wi, wj, h, update, dt, fc,
                    ft, nrm, li, lj)) {
      double nxf[3];
      cross(nrm, ft, nxf);
      for (int c = 0; c < 3; ++c) f[c] += fc[c], t[c] += li * nxf[c];
    }
    for (int c = 0; c < 3; ++c) e[c * kGrainBlock] = h[c];
  }
}
}  // namespace

#if GD_FRICTION_LANES > 1

// W grains of a block per vector (W = 8: the whole block; W = 4: its two halves in turn),
// slot by slot: per lane the operations of row_scalar(), so the same bits, the sums in the
// same order.
void friction_rows(const ContactLaw& L, const Cylinder& cyl, const double* packed,
                   const double* spins, const int* block_start,
                   const int* block_index, int n, int first, int last, double* xi, int* held,
                   bool update, double dt, double* fx, double* fy, double* fz, double* tx,
                   double* ty, double* tz) {
  using V = Lanes;
  constexpr int W = GD_FRICTION_LANES;
  static_assert(W % 4 == 0 && kGrainBlock % W == 0, "lanes: whole fours of a block");
  const V zero = splat(0.0, V{}), dij = splat(kGrainDiameter, zero);
  const V a = splat(kGrainRadius, zero), vdt = splat(dt, zero);
  // A local copy: the history stores below cannot alias it, so its 1 / length is hoisted.
  const Cylinder box = cyl;
  for (int i0 = first; i0 < last; i0 += W) {
    const int b = i0 / kGrainBlock, l0 = i0 % kGrainBlock;
    if (i0 + W > last || i0 + W > n) {  // a partial group: one grain at a time
      for (int i = i0; i < last; ++i) {
        double f[3], t[3];
        row_scalar(L, cyl, packed, spins, block_start, block_index, n, i, xi, update, dt, f, t);
        const int o = i - first;
        fx[o] = f[0], fy[o] = f[1], fz[o] = f[2], tx[o] = t[0], ty[o] = t[1], tz[o] = t[2];
      }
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
      const int* ids = block_index + std::size_t(kGrainBlock) * k + l0;
      V q[6], wj[3];
      columns(packed, kPackedWidth, ids, q);
      const V d[3] = {box.min_image(p[0] - q[0]), p[1] - q[1], p[2] - q[2]};
      double* e = xi + pair_history_offset(k, l0);
      // No lane in contact (the padding of short rows, pairs in the skin): no force, no
      // history (the law would give exactly these zeros).
      if (!any(less(dot(d, d), dij * dij))) {
        if (k < held_end)
          for (int c = 0; c < 3; ++c) store(e + c * kGrainBlock, zero);
        continue;
      }
      last_contact = k;
      columns(packed + 4, kPackedWidth, ids, q + 3);
      columns(spins, kSpinWidth, ids, wj);  // row n: the sentinel's 0
      const V dv[3] = {p[3] - q[3], p[4] - q[4], p[5] - q[5]};
      V h[3] = {load(e, zero), load(e + kGrainBlock, zero), load(e + 2 * kGrainBlock, zero)};
      V fc[3], ft[3], nrm[3], li, lj;
      law<V>(L, dij, a, a, d, dv, wi, wj, h, update, vdt, fc, ft, nrm, li, lj);
      V nxf[3];
      cross(nrm, ft, nxf);
      for (int c = 0; c < 3; ++c) {
        f[c] = f[c] + fc[c];
        t[c] = t[c] + li * nxf[c];
        store(e + c * kGrainBlock, h[c]);
      }
    }
    for (int q = 0; q < W / 4; ++q) held[i0 / 4 + q] = last_contact + 1 - k0;
    double out[6][W];
    for (int c = 0; c < 3; ++c) store(out[c], f[c]), store(out[3 + c], t[c]);
    for (int q = 0; q < W; ++q) {
      const int o = i0 + q - first;
      fx[o] = out[0][q], fy[o] = out[1][q], fz[o] = out[2][q];
      tx[o] = out[3][q], ty[o] = out[4][q], tz[o] = out[5][q];
    }
  }
}

#else

void friction_rows(const ContactLaw& L, const Cylinder& cyl, const double* packed,
                   const double* spins, const int* block_start,
                   const int* block_index, int n, int first, int last, double* xi, int* held,
                   bool update, double dt, double* fx, double* fy, double* fz, double* tx,
                   double* ty, double* tz) {
  (void)held;  // every slot is visited
  for (int i = first; i < last; ++i) {
    double f[3], t[3];
    row_scalar(L, cyl, packed, spins, block_start, block_index, n, i, xi, update, dt, f, t);
    const int o = i - first;
    fx[o] = f[0], fy[o] = f[1], fz[o] = f[2], tx[o] = t[0], ty[o] = t[1], tz[o] = t[2];
  }
}

#endif

}  // namespace gd
