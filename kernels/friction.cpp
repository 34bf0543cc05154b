#include "kernels/avx512.hpp"  // first: see there
#include "kernels/friction.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "kernels/columns.hpp"
#include "kernels/history.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/row_loop.hpp"

namespace gd {

namespace {

// LAMMPS's threshold for turning the history into the new contact plane: below it the
// out-of-plane part is rounding (pair_granular.cpp, EPSILON).
constexpr double kFrameEpsilon = 1e-10;

// The law is written once, below, in lanes.hpp's operators and masks: for one contact
// (double, bool masks) and for a vector of them (Lanes8 with bit masks, Lanes4 with
// all-ones lane masks). Each is one IEEE operation (this file is compiled without
// contraction), so the lanes give the scalar contact's bits.
using lanes::absolute, lanes::any, lanes::both, lanes::greater, lanes::less, lanes::load,
    lanes::none, lanes::nonzero, lanes::select, lanes::splat, lanes::sqrt, lanes::store;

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
// The frictional contact model of the row loop (row_loop.hpp). A slot is loaded in two
// steps: the partners' positions, and only where a lane touches, their velocities, spins
// and the slot's histories. The rows are nearest first (NeighborList::build()), so the
// contacts sit in the first slots: beyond the last slot that had one (ContactHistory::held,
// per four grains; one lane visits every slot) the histories are 0 and are left untouched.
template <class V>
struct TangentialRows {
  static constexpr int W = lanes::kWidth<V>;
  RowJob job;
  double* xi;  // ContactHistory::pairs
  int* held;   // ContactHistory::held
  HistoryStep step;
  TangentialRows(const RowJob& j, ContactHistory& h, const HistoryStep& s)
      : job(j), xi(h.pairs.data()), held(h.held.data()), step(s) {}

  struct Group {
    GrainColumns<V> a;  // own position and velocity
    V w[3];             // own spin
    V f[3], t[3];  // sums of force and torque
    int lane0;     // the first grain's lane in the block
    int k0, held_end, last_contact;
  };
  Group open(const int* self) const {
    const RowsView& rows = job.rows;
    Group g;
    g.a = load_grains<V>(rows.packed, self);
    columns3(rows.spins, kSpinWidth, self, g.w);
    const V zero = splat(0.0, V{});
    for (int m = 0; m < 3; ++m) g.f[m] = g.t[m] = zero;
    const int b = self[0] / kGrainBlock;
    g.lane0 = self[0] % kGrainBlock;
    g.k0 = rows.block_start[b];
    const int slots = rows.block_start[b + 1] - g.k0;
    int reach = slots;
    if constexpr (W % 4 == 0) {
      reach = 0;
      for (int q = 0; q < W / 4; ++q) reach = std::max(reach, held[self[0] / 4 + q]);
    }
    g.held_end = g.k0 + std::min(reach, slots);
    g.last_contact = g.k0 - 1;
    return g;
  }
  void contact(Group& g, int k, const int* ids) const {
    const RowsView& rows = job.rows;
    const V zero = splat(0.0, V{}), dij = splat(kGrainDiameter, zero);
    const V a = splat(kGrainRadius, zero);
    V q[3], wj[3];
    columns3(rows.packed, kPackedWidth, ids, q);
    LanePair<V> c{dij, a, a, {rows.cyl.min_image(g.a.x[0] - q[0]), g.a.x[1] - q[1], g.a.x[2] - q[2]},
                  {}, g.w, wj};
    double* e = xi + pair_history_offset(k, g.lane0);
    // No lane in contact (the padding of short rows, pairs in the skin): no force, no
    // history (the law would give exactly these zeros).
    if (!any(less(dot(c.d, c.d), dij * dij))) {
      if (k < g.held_end)
        for (int m = 0; m < 3; ++m) store(e + m * kGrainBlock, zero);
      return;
    }
    g.last_contact = k;
    V qv[3];
    columns3(rows.packed + 4, kPackedWidth, ids, qv);
    columns3(rows.spins, kSpinWidth, ids, wj);  // row n: the sentinel's 0
    for (int m = 0; m < 3; ++m) c.dv[m] = g.a.v[m] - qv[m];
    V hk[3] = {load(e, zero), load(e + kGrainBlock, zero), load(e + 2 * kGrainBlock, zero)};
    LaneForce<V> o;
    law(job.law, c, hk, step.update, splat(step.dt, zero), o);
    V nxf[3];
    cross(o.n, o.ft, nxf);
    for (int m = 0; m < 3; ++m) {
      g.f[m] = g.f[m] + o.f[m];
      g.t[m] = g.t[m] + o.li * nxf[m];
      store(e + m * kGrainBlock, hk[m]);
    }
  }
  void close(const Group& g, int i0) const {
    if constexpr (W % 4 == 0)
      for (int q = 0; q < W / 4; ++q) held[i0 / 4 + q] = g.last_contact + 1 - g.k0;
    const int o = i0 - job.range.first;
    const ChunkForces& out = job.out;
    store(out.fx + o, g.f[0]), store(out.fy + o, g.f[1]), store(out.fz + o, g.f[2]);
    store(out.tx + o, g.t[0]), store(out.ty + o, g.t[1]), store(out.tz + o, g.t[2]);
  }
};
}  // namespace

void friction_rows(const ContactLaw& law, const RowsView& rows, ContactHistory& h, HistoryStep step,
                   GrainRange range, const ChunkForces& out) {
  row_loop<TangentialRows>(law, rows, range, out, h, step);
}

}  // namespace gd
