// kernels/history_records.hpp: frictional contacts' sliding histories keyed by the
// particles' ids, as a rebuild carries them and a restart stores them (history.hpp).
#pragma once
#include <cstdint>
#include <vector>

namespace gd {

// Partner keys of a record: a grain's id (>= 1), the intruder, or wall grain w as -(w + 1).
inline constexpr int kIntruderPartner = 0;
inline int wall_partner(int w) { return -(w + 1); }

// Histories keyed by ids, sorted by grain id and, for each grain, in its lists' order.
struct HistoryRecords {
  std::vector<std::int32_t> grain, partner;
  std::vector<double> xi;  // 3 per record
  std::size_t size() const { return grain.size(); }
  bool operator==(const HistoryRecords&) const = default;
};

}  // namespace gd
