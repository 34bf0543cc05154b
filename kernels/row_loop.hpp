// kernels/row_loop.hpp: the one loop over the rows of the blocked full list, for every
// contact model. Each grain sums its own row (no writes to another grain's sums), one grain
// per vector lane: the widest lane type of the build (lanes::Wide: 8 lanes with AVX-512, 4
// with AVX2 and FMA) over the whole groups of a block, one lane for the rest of a range. Every
// lane type does the same operations, so a grain's sum has the same bits either way.
//
// The contact model is the loop's template parameter: a class template Model<V> over the
// lane type, built from a RowJob (and what else the model needs) and giving
//   Group open(const int* self)               the own state of grains self[0 .. W)
//   void contact(Group&, int k, const int* ids)   slot k of their rows: partners ids[0 .. W)
//   void close(const Group&, int i0)          the group's sums to the job's out
// It loads what it needs itself (the frictionless model both rows whole, the frictional one
// positions first and the rest only where a lane touches), as HOOMD's pair evaluators say
// what they read. pair_kernel.cpp and friction.cpp instantiate it, each compiled with its
// own contraction rule.
#pragma once
#include <algorithm>
#include <cassert>
#include <cstddef>

#include "kernels/contact_law.hpp"
#include "kernels/lanes.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/rows.hpp"

namespace gd {

// What every row loop reads and where its sums go: grain i's at out[i - range.first].
struct RowJob {
  ContactLaw law;
  RowsView rows;
  GrainRange range;
  ChunkForces out;
};

namespace row_loop_detail {
// One past the last block holding a grain of `range`.
inline int end_block(GrainRange range) { return (range.last + kGrainBlock - 1) / kGrainBlock; }

// Asks for the rows of slots [first, first + kGrainBlock) (at most the sentinel, n) to be
// brought into cache; it changes no result.
inline void prefetch_rows(const double* packed, int first, int n) {
  for (int l = 0; l < kGrainBlock; ++l)
    __builtin_prefetch(packed + std::size_t(kPackedWidth) * std::min(first + l, n));
}

// The rows of grains i0 .. i0 + W of one block, slot by slot.
template <class V, class Model>
inline void group_rows(Model& m, const RowsView& rows, int i0) {
  constexpr int W = lanes::kWidth<V>;
  int self[W];
  for (int q = 0; q < W; ++q) self[q] = i0 + q;
  const int b = i0 / kGrainBlock;
  auto g = m.open(self);
  const int* slot = rows.block_index + i0 % kGrainBlock;
  for (int k = rows.block_start[b]; k < rows.block_start[b + 1]; ++k)
    m.contact(g, k, slot + std::size_t(kGrainBlock) * k);
  m.close(g, i0);
}
// One grain's row in one lane: out of line, so that the registers of the wide loop are
// allocated without it (inlined, GCC 12 kept two of the frictionless loop's sums on the
// stack, a store and a load per contact on its critical path: 5% of the step).
template <class Model>
[[gnu::noinline]] void tail_rows(Model& m, const RowsView& rows, int i) {
  group_rows<double>(m, rows, i);
}
}  // namespace row_loop_detail

// The rows of the grains of `range` (first a whole block), block by block, to `out`. With
// rows.ahead > 0 each block first asks for the rows `ahead` slots further on
// (prefetch_ahead(), pair_kernel.hpp).
//
// The RowJob is built here from the caller's long-lived law, rows and out, and the tail's
// model (whose address leaves the loop, so it lives in memory) only where a range ends
// inside a group: a struct stored just before and read back by wider loads than its
// stores cannot take its values from the store queue; behind the previous chunk's streamed
// stores (kick_kick_drift_rows()) such a read waited for them to drain, 20% of the step at
// 100,000 grains (bench/LOG.md). range.first must be a whole block (asserted in debug
// builds): the sums are stored at out[i - range.first].
template <template <class> class Model, class... Extra>
void row_loop(const ContactLaw& law, const RowsView& rows, GrainRange range, const ChunkForces& out,
              Extra&... extra) {
  using namespace row_loop_detail;
  assert(range.first % kGrainBlock == 0);
  const RowJob job{law, rows, range, out};
  using V = lanes::Wide;
  constexpr int W = lanes::kWidth<V>;
  static_assert(kGrainBlock % W == 0, "whole groups of lanes in a block");
  Model<V> wide{job, extra...};  // a local copy: the loop's stores cannot alias it
  for (int b = range.first / kGrainBlock; b < end_block(range); ++b) {
    const int i0 = b * kGrainBlock;
    if (rows.ahead > 0) prefetch_rows(rows.packed, i0 + rows.ahead, rows.n);
    const int end = std::min(i0 + kGrainBlock, range.last);
    int i = i0;
    for (; i + W <= end; i += W) group_rows<V>(wide, rows, i);
    if (i == end) continue;
    Model<double> one{job, extra...};  // only here: see above
    for (; i < end; ++i) tail_rows(one, rows, i);
  }
}

}  // namespace gd
