#include "kernels/state_hash.hpp"

#include <bit>
#include <vector>

namespace gd {

namespace {
// FNV-1a over the 8 bytes of each double's bit pattern.
struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(double v) {
    std::uint64_t b = std::bit_cast<std::uint64_t>(v);
    for (int k = 0; k < 8; ++k) {
      h ^= (b >> (8 * k)) & 0xff;
      h *= 0x100000001b3ull;
    }
  }
};
}  // namespace

namespace {
void add_state(Fnv& f, const Cylinder& cyl, const Grains& g, const Intruder& in) {
  for (double v : {cyl.wrap(in.x), in.y, in.z, in.vx, in.vy, in.vz}) f.add(v);
  const std::size_t n = g.size();
  std::vector<int> slot_of_id(n + 1, -1);
  for (std::size_t s = 0; s < n; ++s) slot_of_id[g.id[s]] = int(s);
  for (std::size_t id = 1; id <= n; ++id) {
    const int s = slot_of_id[id];
    for (double v : {cyl.wrap(g.x[s]), g.y[s], g.z[s], g.vx[s], g.vy[s], g.vz[s]}) f.add(v);
  }
}
}  // namespace

std::uint64_t state_hash(const Cylinder& cyl, const Grains& g, const Intruder& in) {
  Fnv f;
  add_state(f, cyl, g, in);
  return f.h;
}

std::uint64_t state_hash(const Cylinder& cyl, const Grains& g, const Intruder& in,
                         const HistoryRecords& history) {
  Fnv f;
  add_state(f, cyl, g, in);
  for (double v : {in.wx, in.wy, in.wz}) f.add(v);
  const std::size_t n = g.size();
  std::vector<int> slot_of_id(n + 1, -1);
  for (std::size_t s = 0; s < n; ++s) slot_of_id[g.id[s]] = int(s);
  for (std::size_t id = 1; id <= n && g.spin; ++id) {
    const int s = slot_of_id[id];
    for (double v : {g.wx[s], g.wy[s], g.wz[s]}) f.add(v);
  }
  for (std::size_t k = 0; k < history.size(); ++k) {
    f.add(double(history.grain[k]));
    f.add(double(history.partner[k]));
    for (int c = 0; c < 3; ++c) f.add(history.xi[3 * k + c]);
  }
  return f.h;
}

}  // namespace gd
