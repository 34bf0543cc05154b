// The row loop (kernels/row_loop.hpp) of both contact models against a plain loop over the
// same rows, and its lane types against each other.
//
// Exact, not to a tolerance: the loop promises each grain the sum of its row in slot order
// by the law's own operations, in whichever lane a grain lands (the widest lanes for the
// whole groups of a range, one lane for the rest). The reference below is that definition
// written out, one contact at a time, through the law's scalar entry points. The lane
// check runs a range that ends inside a group, so its last grains go through the one-lane
// path, and a second range starting at the same block, where the same grains fill a whole
// group of the build's widest lanes: every bit must agree (in a build without vector
// lanes both are one lane, and only the range's end is tested).
#include <gtest/gtest.h>

#include <vector>

#include "kernels/cell_list.hpp"
#include "kernels/friction.hpp"
#include "kernels/history.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/pair_kernel.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

constexpr int kGrains = 701;  // not a whole block: the last block has 5 grains
const Cylinder kCyl{4.0, 9.0};  // short: rows cross the periodic seam

struct Rows {
  Grains g;
  CellGrid grid;
  CellList cells;
  NeighborList nl;
  Doubles packed, spins;
  ContactLaw law;

  explicit Rows(std::uint64_t seed) : g(test::random_grains(kCyl, kGrains, 0.3, seed)), grid(kCyl, 1.1) {
    cells.build(grid, g);
    Doubles scratch;
    Ints iscratch;
    g.permute(cells.order(), scratch, iscratch);
    g.set_spin(true);
    Rng rng(seed + 5);
    for (int i = 0; i < kGrains; ++i)
      g.wx[i] = rng.uniform(-1, 1), g.wy[i] = rng.uniform(-1, 1), g.wz[i] = rng.uniform(-1, 1);
    nl.build(1.1, kCyl, grid, cells, g, /*nearest_first=*/true);
    pack_state(g, packed);
    pack_spins(g, spins);
    law = test::default_engine().law;
    law.mu = 0.3;
    law.kt = 2.0 / 7.0 * law.k;
    law.gamma_t = 0.5 * law.zeta;
  }
  RowsView view(bool spin) const {
    return {packed.data(), spin ? spins.data() : nullptr, nl.block_start().data(),
            nl.block_index().data(), kGrains, 0, kCyl};
  }
};

// Forces and torques of a range, grain i at [i - first].
struct Sums {
  std::vector<double> f[6];
  explicit Sums(int n) {
    for (auto& c : f) c.assign(std::size_t(n), 0.0);
  }
  ChunkForces out() { return {f[0].data(), f[1].data(), f[2].data(), f[3].data(), f[4].data(), f[5].data()}; }
};

const double* row_of(const Doubles& d, int width, int i) { return d.data() + std::size_t(width) * i; }

// The separation d = r_i - r_j (minimum image) and relative velocity dv = v_i - v_j of the
// packed rows of grains i and j.
void pair_of(const Rows& r, int i, int j, double d[3], double dv[3]) {
  const double* a = row_of(r.packed, kPackedWidth, i);
  const double* o = row_of(r.packed, kPackedWidth, j);
  d[0] = kCyl.min_image(a[0] - o[0]), d[1] = a[1] - o[1], d[2] = a[2] - o[2];
  dv[0] = a[4] - o[4], dv[1] = a[5] - o[5], dv[2] = a[6] - o[6];
}

TEST(RowLoop, FrictionlessRowsAreTheSlotOrderSumOfTheLaw) {
  Rows r(11);
  Sums s(kGrains);
  full_block_forces(r.law, r.view(false), {0, kGrains}, s.out());
  const auto& start = r.nl.block_start();
  const auto& index = r.nl.block_index();
  int touching = 0;
  for (int i = 0; i < kGrains; ++i) {
    const int b = i / kGrainBlock, l = i % kGrainBlock;
    double ref[3] = {0, 0, 0};
    for (int k = start[b]; k < start[b + 1]; ++k) {
      double d[3], dv[3];
      pair_of(r, i, index[std::size_t(kGrainBlock) * k + l], d, dv);
      const double c = contact_scale(r.law, kGrainDiameter, d, dv);
      touching += c != 0.0;
      for (int m = 0; m < 3; ++m) ref[m] = lanes::fmadd(c, d[m], ref[m]);
    }
    for (int m = 0; m < 3; ++m) ASSERT_EQ(s.f[m][i], ref[m]) << "grain " << i << " component " << m;
  }
  EXPECT_GT(touching, kGrains) << "the configuration must have contacts";
}

// Two passes, the grains moved between them so that contacts open and close: the second
// pass runs on the histories and the held bounds (ContactHistory::held) the first left,
// and a slot whose contact opened must come back zeroed. Every slot's history is compared,
// touching or not.
TEST(RowLoop, FrictionalRowsAreTheSlotOrderSumOfTheLaw) {
  Rows r(12);
  ContactHistory h;
  h.size_for(r.nl.block_index().size(), kGrains, 0, 0);
  std::vector<double> ref(h.pairs.size(), 0.0);  // the reference's histories, same layout
  const HistoryStep step{true, 0.01};
  const auto& start = r.nl.block_start();
  const auto& index = r.nl.block_index();
  std::vector<char> touched(ref.size() / 3, 0);
  int opened = 0, held = 0, touching = 0;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      Rng rng(99);
      for (int i = 0; i < kGrains; ++i)
        r.g.x[i] += rng.uniform(-0.1, 0.1), r.g.y[i] += rng.uniform(-0.1, 0.1), r.g.z[i] += rng.uniform(-0.1, 0.1);
      pack_state(r.g, r.packed);
    }
    Sums s(kGrains);
    friction_rows(r.law, r.view(true), h, step, {0, kGrains}, s.out());
    for (int i = 0; i < kGrains; ++i) {
      const int b = i / kGrainBlock, l = i % kGrainBlock;
      double f[3] = {0, 0, 0}, t[3] = {0, 0, 0};
      for (int k = start[b]; k < start[b + 1]; ++k) {
        const int j = index[std::size_t(kGrainBlock) * k + l];
        ContactPair c{kGrainDiameter, spin_side(kGrainRadius, row_of(r.spins, kSpinWidth, i)),
                      spin_side(kGrainRadius, row_of(r.spins, kSpinWidth, j)), {}, {}};
        pair_of(r, i, j, c.d, c.dv);
        const std::size_t e = pair_history_offset(k, l);
        double xi[3] = {ref[e], ref[e + kGrainBlock], ref[e + 2 * kGrainBlock]};
        const bool now = frictional_contact(r.law, c, xi, step, {f, t, nullptr});
        for (int m = 0; m < 3; ++m) ref[e + std::size_t(m) * kGrainBlock] = xi[m];
        char& was = touched[std::size_t(k) * kGrainBlock + std::size_t(l)];
        if (pass == 1) opened += was && !now;
        was = now;
        touching += now;
        held += tangential_energy(r.law, xi) > 0.0;
        for (int m = 0; m < 3; ++m)
          ASSERT_EQ(h.pairs[e + std::size_t(m) * kGrainBlock], xi[m]) << "history of grain " << i << ", pass " << pass;
      }
      for (int m = 0; m < 3; ++m) {
        ASSERT_EQ(s.f[m][i], f[m]) << "force of grain " << i << ", pass " << pass;
        ASSERT_EQ(s.f[3 + m][i], t[m]) << "torque of grain " << i << ", pass " << pass;
      }
    }
  }
  EXPECT_GT(touching, 2 * kGrains) << "the configuration must have contacts";
  EXPECT_GT(held, touching / 2) << "the tangential part must act";
  EXPECT_GT(opened, 50) << "the second pass must open contacts";
}

// A range that ends inside a group (its last grains in one lane) and one from the same
// block to the end (the same grains in a whole group): the same bits.
TEST(RowLoop, EveryLaneTypeGivesTheSameBits) {
  Rows r(13);
  for (const int cut : {3, 8 * 40 + 5, 8 * 60 + 2, 8 * 86 + 7}) {
    const int from = cut / kGrainBlock * kGrainBlock;
    for (const bool spin : {false, true}) {
      Sums head(cut), tail(kGrains - from);
      ContactHistory h1, h2;
      for (ContactHistory* h : {&h1, &h2}) h->size_for(r.nl.block_index().size(), kGrains, 0, 0);
      const HistoryStep step{true, 0.01};
      if (spin) {
        friction_rows(r.law, r.view(true), h1, step, {0, cut}, head.out());
        friction_rows(r.law, r.view(true), h2, step, {from, kGrains}, tail.out());
      } else {
        full_block_forces(r.law, r.view(false), {0, cut}, head.out());
        full_block_forces(r.law, r.view(false), {from, kGrains}, tail.out());
      }
      const int components = spin ? 6 : 3;
      for (int i = from; i < cut; ++i)
        for (int m = 0; m < components; ++m)
          ASSERT_EQ(head.f[m][i], tail.f[m][i - from]) << "cut " << cut << " grain " << i << " friction " << spin;
      if (!spin) continue;
      const auto& start = r.nl.block_start();
      const int b = from / kGrainBlock;
      for (int k = start[b]; k < start[b + 1]; ++k)
        for (int l = 0; l < cut - from; ++l)
          for (int m = 0; m < 3; ++m) {
            const std::size_t e = pair_history_offset(k, l) + std::size_t(m) * kGrainBlock;
            ASSERT_EQ(h1.pairs[e], h2.pairs[e]) << "history, cut " << cut;
          }
    }
  }
}

}  // namespace
}  // namespace gd
