#include "kernels/avx512.hpp"
#include "kernels/pair_kernel.hpp"

#include "kernels/columns4.hpp"

#include "kernels/neighbor_list.hpp"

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
// One past the last block holding a grain of `range`.
inline int end_block(GrainRange range) { return (range.last + kGrainBlock - 1) / kGrainBlock; }

// Asks for the rows of slots [first, first + kGrainBlock) (at most the sentinel, n) to be
// brought into cache; it changes no result.
inline void prefetch_rows(const double* packed, int first, int n) {
  for (int l = 0; l < kGrainBlock; ++l)
    __builtin_prefetch(packed + std::size_t(kPackedWidth) * std::min(first + l, n));
}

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

namespace {
struct Columns {
  __m512d x, y, z, vx, vy, vz;
};

// The states of grains ids[0..7]: eight rows of the packed array, transposed to columns.
// Three shuffle stages; the two padding columns are never formed (20 shuffles).
inline Columns load_columns(const double* packed, const int* ids) {
  const __m512d r0 = _mm512_load_pd(packed + kPackedWidth * ids[0]);
  const __m512d r1 = _mm512_load_pd(packed + kPackedWidth * ids[1]);
  const __m512d r2 = _mm512_load_pd(packed + kPackedWidth * ids[2]);
  const __m512d r3 = _mm512_load_pd(packed + kPackedWidth * ids[3]);
  const __m512d r4 = _mm512_load_pd(packed + kPackedWidth * ids[4]);
  const __m512d r5 = _mm512_load_pd(packed + kPackedWidth * ids[5]);
  const __m512d r6 = _mm512_load_pd(packed + kPackedWidth * ids[6]);
  const __m512d r7 = _mm512_load_pd(packed + kPackedWidth * ids[7]);
  // t0 = (r0[0] r1[0] | r0[2] r1[2] | r0[4] r1[4] | r0[6] r1[6]), t1 the odd columns.
  const __m512d t0 = _mm512_unpacklo_pd(r0, r1), t1 = _mm512_unpackhi_pd(r0, r1);
  const __m512d t2 = _mm512_unpacklo_pd(r2, r3), t3 = _mm512_unpackhi_pd(r2, r3);
  const __m512d t4 = _mm512_unpacklo_pd(r4, r5), t5 = _mm512_unpackhi_pd(r4, r5);
  const __m512d t6 = _mm512_unpacklo_pd(r6, r7), t7 = _mm512_unpackhi_pd(r6, r7);
  // 0x88 takes 128-bit lanes 0 and 2 of each source, 0xDD lanes 1 and 3.
  // u0 = (r0[0] r1[0] | r0[4] r1[4] | r2[0] r3[0] | r2[4] r3[4]) and so on.
  const __m512d u0 = _mm512_shuffle_f64x2(t0, t2, 0x88), u4 = _mm512_shuffle_f64x2(t4, t6, 0x88);
  const __m512d u1 = _mm512_shuffle_f64x2(t1, t3, 0x88), u5 = _mm512_shuffle_f64x2(t5, t7, 0x88);
  const __m512d u2 = _mm512_shuffle_f64x2(t0, t2, 0xDD), u6 = _mm512_shuffle_f64x2(t4, t6, 0xDD);
  return {_mm512_shuffle_f64x2(u0, u4, 0x88), _mm512_shuffle_f64x2(u1, u5, 0x88),
          _mm512_shuffle_f64x2(u2, u6, 0x88), _mm512_shuffle_f64x2(u0, u4, 0xDD),
          _mm512_shuffle_f64x2(u1, u5, 0xDD), _mm512_shuffle_f64x2(u2, u6, 0xDD)};
}

// contact_scale() of contact.hpp on eight pairs, the law itself in eight lanes, added to
// the rows' sums by fused multiply-adds, as the scalar and AVX2 loops add.
inline void pair_lanes(const ContactLaw& law, const Cylinder& cyl, const Columns& a,
                       const Columns& b, __m512d sums[3]) {
  using lanes::Lanes8;
  const Lanes8 d[3] = {cyl.min_image(Lanes8{_mm512_sub_pd(a.x, b.x)}), {_mm512_sub_pd(a.y, b.y)},
                       {_mm512_sub_pd(a.z, b.z)}};
  const Lanes8 dv[3] = {{_mm512_sub_pd(a.vx, b.vx)}, {_mm512_sub_pd(a.vy, b.vy)},
                        {_mm512_sub_pd(a.vz, b.vz)}};
  const Lanes8 s = contact_scale(law, lanes::splat(kGrainDiameter, d[0]), d, dv);
  for (int c = 0; c < 3; ++c) sums[c] = _mm512_fmadd_pd(s.v, d[c].v, sums[c]);
}

}  // namespace

namespace {
// In place 8x8 transpose: rows to columns and back (the network of load_columns, all
// eight outputs; 24 shuffles).
inline void transpose8(__m512d r[8]) {
  const __m512d t0 = _mm512_unpacklo_pd(r[0], r[1]), t1 = _mm512_unpackhi_pd(r[0], r[1]);
  const __m512d t2 = _mm512_unpacklo_pd(r[2], r[3]), t3 = _mm512_unpackhi_pd(r[2], r[3]);
  const __m512d t4 = _mm512_unpacklo_pd(r[4], r[5]), t5 = _mm512_unpackhi_pd(r[4], r[5]);
  const __m512d t6 = _mm512_unpacklo_pd(r[6], r[7]), t7 = _mm512_unpackhi_pd(r[6], r[7]);
  const __m512d u0 = _mm512_shuffle_f64x2(t0, t2, 0x88), u4 = _mm512_shuffle_f64x2(t4, t6, 0x88);
  const __m512d u1 = _mm512_shuffle_f64x2(t1, t3, 0x88), u5 = _mm512_shuffle_f64x2(t5, t7, 0x88);
  const __m512d u2 = _mm512_shuffle_f64x2(t0, t2, 0xDD), u6 = _mm512_shuffle_f64x2(t4, t6, 0xDD);
  const __m512d u3 = _mm512_shuffle_f64x2(t1, t3, 0xDD), u7 = _mm512_shuffle_f64x2(t5, t7, 0xDD);
  r[0] = _mm512_shuffle_f64x2(u0, u4, 0x88), r[4] = _mm512_shuffle_f64x2(u0, u4, 0xDD);
  r[1] = _mm512_shuffle_f64x2(u1, u5, 0x88), r[5] = _mm512_shuffle_f64x2(u1, u5, 0xDD);
  r[2] = _mm512_shuffle_f64x2(u2, u6, 0x88), r[6] = _mm512_shuffle_f64x2(u2, u6, 0xDD);
  r[3] = _mm512_shuffle_f64x2(u3, u7, 0x88), r[7] = _mm512_shuffle_f64x2(u3, u7, 0xDD);
}
}  // namespace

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

static_assert(kGrainBlock == 8, "one grain per lane of a 512-bit vector");

void full_block_forces(const ContactLaw& law, const RowsView& rows, GrainRange range,
                       const ChunkForces& out) {
  // A local copy of the view (stores through the force pointers cannot then alias its
  // fields, and the domain's 1 / length is hoisted out of the loops).
  [[maybe_unused]] const auto [packed, spins, block_start, block_index, n, ahead, cyl] = rows;
  double *fx = out.fx, *fy = out.fy, *fz = out.fz;  // (as kick_kick_drift_rows())
  for (int b = range.first / kGrainBlock; b < end_block(range); ++b) {
    const int i0 = b * kGrainBlock;
    if (ahead > 0) prefetch_rows(packed, i0 + ahead, n);
    int ids[kGrainBlock];
    for (int l = 0; l < kGrainBlock; ++l) ids[l] = std::min(i0 + l, n);  // n: the sentinel
    const Columns a = load_columns(packed, ids);
    __m512d sums[3] = {_mm512_setzero_pd(), _mm512_setzero_pd(), _mm512_setzero_pd()};
    for (int k = block_start[b]; k < block_start[b + 1]; ++k)
      pair_lanes(law, cyl, a, load_columns(packed, block_index + kGrainBlock * k), sums);
    const __mmask8 keep = n - i0 >= kGrainBlock ? 0xFF : __mmask8((1u << (n - i0)) - 1);
    const int o = i0 - range.first;
    _mm512_mask_storeu_pd(fx + o, keep, sums[0]);
    _mm512_mask_storeu_pd(fy + o, keep, sums[1]);
    _mm512_mask_storeu_pd(fz + o, keep, sums[2]);
  }
}

#else

double kick_kick_drift_rows(const DriftRows& d, const ChunkForces& f, GrainRange range) {
  return kick_kick_drift_tail(d, f, range, range.first);  // no streaming without AVX-512
}

#if defined(__AVX2__) && defined(__FMA__)

namespace {
struct Columns4 {
  lanes::Lanes4 x, y, z, vx, vy, vz;
};

// The states of grains ids[0..3]: the two halves of four packed rows, each a 4x4
// transpose (x y z 0 -> columns x, y, z; vx vy vz 0 -> vx, vy, vz).
inline Columns4 load_columns4(const double* packed, const int* ids) {
  Columns4 c;
  gd::load_columns4(packed, kPackedWidth, ids, c.x.v, c.y.v, c.z.v);
  gd::load_columns4(packed + 4, kPackedWidth, ids, c.vx.v, c.vy.v, c.vz.v);
  return c;
}
}  // namespace

const char* pair_kernel_isa() { return "avx2"; }

// Four grains per vector, the two halves of a block in turn: per lane the same
// operations in the same order as the scalar loop below (contact.hpp's law in lanes, the
// row summed by fused multiply-adds in slot order), so the same bits.
void full_block_forces(const ContactLaw& law, const RowsView& rows, GrainRange range,
                       const ChunkForces& out) {
  using lanes::Lanes4;
  // A local copy of the view, as in the AVX-512 kernel.
  [[maybe_unused]] const auto [packed, spins, block_start, block_index, n, ahead, cyl] = rows;
  const Lanes4 dij{_mm256_set1_pd(kGrainDiameter)};
  for (int b = range.first / kGrainBlock; b < end_block(range); ++b) {
    const int i0 = b * kGrainBlock;
    if (ahead > 0) prefetch_rows(packed, i0 + ahead, n);
    for (int half = 0; half < kGrainBlock / 4 && i0 + 4 * half < n; ++half) {
      int ids[4];
      for (int l = 0; l < 4; ++l) ids[l] = std::min(i0 + 4 * half + l, n);  // n: the sentinel
      const Columns4 a = load_columns4(packed, ids);
      Lanes4 sx{_mm256_setzero_pd()}, sy = sx, sz = sx;
      for (int k = block_start[b]; k < block_start[b + 1]; ++k) {
        const Columns4 o = load_columns4(packed, block_index + kGrainBlock * k + 4 * half);
        const Lanes4 d[3] = {cyl.min_image(lanes::sub(a.x, o.x)), lanes::sub(a.y, o.y),
                             lanes::sub(a.z, o.z)};
        const Lanes4 dv[3] = {lanes::sub(a.vx, o.vx), lanes::sub(a.vy, o.vy), lanes::sub(a.vz, o.vz)};
        const Lanes4 s = contact_scale(law, dij, d, dv);
        sx = lanes::fmadd(s, d[0], sx);
        sy = lanes::fmadd(s, d[1], sy);
        sz = lanes::fmadd(s, d[2], sz);
      }
      alignas(32) double sums[3][4];
      _mm256_store_pd(sums[0], sx.v);
      _mm256_store_pd(sums[1], sy.v);
      _mm256_store_pd(sums[2], sz.v);
      for (int l = 0; l < 4 && i0 + 4 * half + l < n; ++l) {
        const int o = i0 + 4 * half + l - range.first;
        out.fx[o] = sums[0][l], out.fy[o] = sums[1][l], out.fz[o] = sums[2][l];
      }
    }
  }
}

#else

const char* pair_kernel_isa() { return "portable"; }

void full_block_forces(const ContactLaw& law, const RowsView& rows, GrainRange range,
                       const ChunkForces& out) {
  // A local copy of the view, as in the AVX-512 kernel.
  [[maybe_unused]] const auto [packed, spins, block_start, block_index, n, ahead, cyl] = rows;
  for (int b = range.first / kGrainBlock; b < end_block(range); ++b) {
    if (ahead > 0) prefetch_rows(packed, b * kGrainBlock + ahead, n);
    for (int l = 0; l < kGrainBlock && b * kGrainBlock + l < n; ++l) {
      const int i = b * kGrainBlock + l;
      const double* a = packed + std::size_t(kPackedWidth) * i;
      double sx = 0, sy = 0, sz = 0;
      for (int k = block_start[b]; k < block_start[b + 1]; ++k) {
        const double* o = packed + std::size_t(kPackedWidth) * block_index[kGrainBlock * k + l];
        const double d[3] = {cyl.min_image(a[0] - o[0]), a[1] - o[1], a[2] - o[2]};
        const double dv[3] = {a[4] - o[4], a[5] - o[5], a[6] - o[6]};
        const double s = contact_scale(law, kGrainDiameter, d, dv);
        sx = lanes::fmadd(s, d[0], sx), sy = lanes::fmadd(s, d[1], sy), sz = lanes::fmadd(s, d[2], sz);
      }
      const int o = i - range.first;
      out.fx[o] = sx, out.fy[o] = sy, out.fz[o] = sz;
    }
  }
}

#endif  // AVX2

#endif

}  // namespace gd
