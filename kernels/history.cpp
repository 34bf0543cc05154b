#include "kernels/history.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace gd {

void ContactHistory::size_for(std::size_t pair_slots, int n, std::size_t intruder_entries,
                              std::size_t wall_entries) {
  pairs.assign(3 * pair_slots, 0.0);
  held.assign(std::size_t(n + 3) / 4, std::numeric_limits<int>::max());
  intruder.assign(3 * intruder_entries, 0.0);
  wall.assign(3 * wall_entries, 0.0);
}

std::size_t ContactHistory::bytes() const {
  return heap_bytes(pairs) + heap_bytes(intruder) + heap_bytes(wall) + heap_bytes(held);
}

namespace {
// Calls visit(partner key, entry's first double, stride of its components) for each list
// entry of grain slot i, in the lists' order: its row of the full list, the intruder, its
// bump-list entries.
template <class Xi, class Visit>
void for_entries(const HistoryLists& L, Xi* pairs, Xi* intruder, Xi* wall, int i, Visit visit) {
  const NeighborList& nl = L.nl;
  const int n = int(L.id.size());
  const int b = i / kGrainBlock, l = i % kGrainBlock;
  const int* index = nl.block_index().data();
  for (int k = nl.block_start()[b]; k < nl.block_start()[b + 1]; ++k) {
    const std::size_t e = std::size_t(kGrainBlock) * k + l;
    if (index[e] < n) visit(L.id[index[e]], pairs + pair_history_offset(k, l), kGrainBlock);
  }
  const auto c = std::lower_bound(L.intruder_near.begin(), L.intruder_near.end(), i);
  if (c != L.intruder_near.end() && *c == i)
    visit(kIntruderPartner, intruder + 3 * std::size_t(c - L.intruder_near.begin()), 1);
  const auto w = std::lower_bound(L.wall_near.begin(), L.wall_near.end(), i);
  if (!L.wall_start.empty() && w != L.wall_near.end() && *w == i) {
    const std::size_t k = std::size_t(w - L.wall_near.begin());
    for (int e = L.wall_start[k]; e < L.wall_start[k + 1]; ++e)
      visit(wall_partner(L.wall_index[e]), wall + 3 * std::size_t(e), 1);
  }
}

std::vector<int> slots_by_id(std::span<const int> id) {
  std::vector<int> slot(id.size() + 1, -1);
  for (std::size_t s = 0; s < id.size(); ++s) {
    if (id[s] < 1 || std::size_t(id[s]) > id.size() || slot[id[s]] >= 0)
      throw std::invalid_argument("contact history: grain ids are not 1..N");
    slot[id[s]] = int(s);
  }
  return slot;
}
}  // namespace

HistoryRecords to_records(const ContactHistory& h, const HistoryLists& lists) {
  HistoryRecords r;
  if (h.pairs.empty() && h.intruder.empty() && h.wall.empty()) return r;
  const std::vector<int> slot = slots_by_id(lists.id);
  for (std::size_t id = 1; id < slot.size(); ++id)
    for_entries(lists, h.pairs.data(), h.intruder.data(), h.wall.data(), slot[id],
                [&](int partner, const double* xi, int stride) {
                  if (xi[0] == 0.0 && xi[stride] == 0.0 && xi[2 * stride] == 0.0) return;
                  r.grain.push_back(std::int32_t(id));
                  r.partner.push_back(partner);
                  for (int c = 0; c < 3; ++c) r.xi.push_back(xi[c * stride]);
                });
  return r;
}

void from_records(const HistoryRecords& r, const HistoryLists& lists, ContactHistory& h) {
  h.size_for(lists.nl.block_index().size(), int(lists.nl.rows()), lists.intruder_near.size(),
             lists.wall_index.size());
  if (r.size() == 0) return;
  const std::vector<int> slot = slots_by_id(lists.id);
  std::size_t a = 0;
  while (a < r.size()) {
    std::size_t e = a;
    while (e < r.size() && r.grain[e] == r.grain[a]) ++e;  // grain r.grain[a]'s records [a, e)
    if (r.grain[a] < 1 || std::size_t(r.grain[a]) >= slot.size())
      throw std::invalid_argument("contact history: a record names a grain that does not exist");
    for_entries(lists, h.pairs.data(), h.intruder.data(), h.wall.data(), slot[r.grain[a]],
                [&](int partner, double* xi, int stride) {
                  for (std::size_t q = a; q < e; ++q)
                    if (r.partner[q] == partner) {
                      for (int c = 0; c < 3; ++c) xi[c * stride] = r.xi[3 * q + c];
                      return;
                    }
                });
    a = e;
  }
}

}  // namespace gd
