#include "state_hash.hpp"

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

std::uint64_t state_hash(const Cylinder& cyl, const Grains& g, const Intruder& in) {
  Fnv f;
  for (double v : {cyl.wrap(in.x), in.y, in.z, in.vx, in.vy, in.vz}) f.add(v);
  const std::size_t n = g.size();
  std::vector<int> slot_of_id(n + 1, -1);
  for (std::size_t s = 0; s < n; ++s) slot_of_id[g.id[s]] = int(s);
  for (std::size_t id = 1; id <= n; ++id) {
    const int s = slot_of_id[id];
    for (double v : {cyl.wrap(g.x[s]), g.y[s], g.z[s], g.vx[s], g.vy[s], g.vz[s]}) f.add(v);
  }
  return f.h;
}

}  // namespace gd
