// kernels/history.hpp: the sliding histories of frictional contacts (friction.hpp), kept
// where the passes read them and carried across list rebuilds, re-sorts and restarts by the
// particles' ids.
//
// In a pass each history sits beside its list entry: the grain-grain ones one per slot of
// the blocked full list (both grains of a contact keep their own copy, xi_ji = -xi_ij), the
// intruder's one per entry of its list, the bumpy wall's one per entry of the bump list.
// Only the owning grain's pass reads and writes an entry, so no atomics and no order
// between threads. A rebuild changes every list: to_records() first writes the non-zero
// histories keyed by (grain id, partner), from_records() puts them beside the new lists'
// entries. The records are also what a restart stores.
#pragma once
#include <span>
#include <vector>

#include "kernels/aligned.hpp"
#include "kernels/history_records.hpp"
#include "kernels/neighbor_list.hpp"

namespace gd {

// Entry (slot k, lane l) of the blocked list keeps its history at
// pairs[pair_history_offset(k, l) + c kGrainBlock], c = 0, 1, 2: a slot's lanes side by
// side, so that a vector of lanes loads each component at once.
inline std::size_t pair_history_offset(int k, int l) {
  return 3 * std::size_t(kGrainBlock) * std::size_t(k) + std::size_t(l);
}

struct ContactHistory {
  Doubles pairs;     // 3 per slot of NeighborList::block_index() (pair_history_offset())
  Doubles intruder;  // 3 per entry of the intruder's list
  Doubles wall;      // 3 per entry of the bump list (BumpyWall)
  // Per four grains of a block (grains 4q .. 4q + 3): how many of the block's first slots
  // may hold a non-zero history of theirs; the slots beyond are 0 and need not be touched
  // (friction_rows()). After a resize: all.
  Ints held;

  // Zeroed histories for the lists' sizes (pair_slots: of the blocked list of n grains).
  void size_for(std::size_t pair_slots, int n, std::size_t intruder_entries,
                std::size_t wall_entries);
  std::size_t bytes() const;
};

// What to_records() and from_records() read: the lists the histories sit beside.
struct HistoryLists {
  const NeighborList& nl;
  std::span<const int> intruder_near;
  // The bump list (BumpyWall): for entry k of wall_near, wall grains
  // wall_index[wall_start[k] .. wall_start[k + 1]); empty for a smooth wall.
  std::span<const int> wall_near, wall_start, wall_index;
  std::span<const int> id;  // grain ids by slot
};

HistoryRecords to_records(const ContactHistory& h, const HistoryLists& lists);
// Sizes h for the lists and fills the entries that have a record; the others are 0.
void from_records(const HistoryRecords& r, const HistoryLists& lists, ContactHistory& h);

}  // namespace gd
