#include "kernels/bumpy_wall.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "kernels/contact.hpp"

namespace gd {

BumpyWall make_bumpy_wall(const Cylinder& cyl) {
  BumpyWall w;
  w.centre_radius = cyl.radius + kGrainRadius;
  const double pi = std::numbers::pi;
  // The most grains per ring with chords of at least a diameter.
  w.per_ring = int(std::floor(pi / std::asin(kGrainDiameter / (2.0 * w.centre_radius))));
  const int half = int(std::lround(cyl.length / std::sqrt(3.0)));  // pairs of rings
  w.rings = 2 * std::max(half, 1);
  w.ring_spacing = cyl.length / w.rings;
  if (w.per_ring < 3) throw std::invalid_argument("bumpy wall: the cylinder is too narrow");
  w.x.resize(std::size_t(w.rings) * w.per_ring);
  w.y.resize(w.x.size());
  w.z.resize(w.x.size());
  for (int r = 0; r < w.rings; ++r)
    for (int j = 0; j < w.per_ring; ++j) {
      const std::size_t k = std::size_t(r) * w.per_ring + j;
      const double theta = 2.0 * pi * (j + 0.5 * (r % 2)) / w.per_ring;
      w.x[k] = (r + 0.5) * w.ring_spacing;
      w.y[k] = w.centre_radius * std::cos(theta);
      w.z[k] = w.centre_radius * std::sin(theta);
    }
  return w;
}

void build_bump_list(const BumpyWall& w, const Cylinder& cyl, const Grains& g,
                     std::span<const int> near, double range, BumpList& out) {
  std::vector<int>& start = out.start;
  std::vector<int>& index = out.index;
  start.assign(near.size() + 1, 0);
  index.clear();
  const double pi = std::numbers::pi;
  const double r2 = range * range;
  // Rings and places along a ring that can hold a wall grain within range.
  const int ring_reach = int(std::ceil(range / w.ring_spacing)) + 1;
  const int rings = std::min(2 * ring_reach + 1, w.rings);
  const double spacing = 2.0 * pi * w.centre_radius / w.per_ring;
  const int along = std::min(2 * (int(std::ceil(range / spacing)) + 1) + 1, w.per_ring);
  for (std::size_t k = 0; k < near.size(); ++k) {
    const int i = near[k];
    const double xw = cyl.wrap(g.x[i]);
    const int r_mid = int(std::floor(xw / w.ring_spacing));
    const double theta = std::atan2(g.z[i], g.y[i]);
    for (int dr = 0; dr < rings; ++dr) {
      const int r = ((r_mid - rings / 2 + dr) % w.rings + w.rings) % w.rings;
      const double shift = 0.5 * (r % 2);
      const int j_mid = int(std::lround(theta / (2.0 * pi) * w.per_ring - shift));
      for (int dj = 0; dj < along; ++dj) {
        const int j = ((j_mid - along / 2 + dj) % w.per_ring + w.per_ring) % w.per_ring;
        const int b = r * w.per_ring + j;
        if (squared(cyl.min_image(g.x[i] - w.x[b]), g.y[i] - w.y[b], g.z[i] - w.z[b]) < r2)
          index.push_back(b);
      }
    }
    start[k + 1] = int(index.size());
  }
}

}  // namespace gd
