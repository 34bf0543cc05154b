// tests/support.hpp: small builders shared by the tests.
#pragma once
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "setup/fire.hpp"
#include "setup/packing.hpp"
#include "setup/rng.hpp"
#include "sim/system.hpp"

namespace gd::test {

// A fresh folder under the system's temporary directory, removed with everything in it.
struct TempDir {
  std::filesystem::path dir;
  TempDir() {
    static std::atomic<int> count{0};
    dir = std::filesystem::temp_directory_path() /
          ("granudrag_test_" + std::to_string(getpid()) + "_" + std::to_string(count++));
    std::filesystem::create_directories(dir);
  }
  ~TempDir() { std::filesystem::remove_all(dir); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (dir / name).string(); }
};

// Standard normal deviates from a seed.
struct Gauss {
  Rng rng;
  explicit Gauss(std::uint64_t seed) : rng(seed) {}
  double operator()() { return rng.gaussian(); }
};

struct Body {
  double x, y, z, vx, vy, vz;
};

// Grains with ids 1..n in the given order.
inline Grains make_grains(const std::vector<Body>& bodies) {
  Grains g;
  g.resize(bodies.size());
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Body& b = bodies[i];
    g.x[i] = b.x, g.y[i] = b.y, g.z[i] = b.z;
    g.vx[i] = b.vx, g.vy[i] = b.vy, g.vz[i] = b.vz;
    g.id[i] = int(i + 1);
  }
  return g;
}

inline Intruder make_intruder(double diameter, double x, double y = 0, double z = 0) {
  Intruder in;
  in.diameter = diameter;
  in.mass = diameter * diameter * diameter;
  in.x = x, in.y = y, in.z = z;
  return in;
}

// Grains uniform in the cylinder (overlaps allowed, some beyond the wall), random
// velocities in [-vmax, vmax]^3: a hard case for lists and kernels.
inline Grains random_grains(const Cylinder& cyl, int n, double vmax, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Body> b(n);
  for (auto& p : b) {
    double y, z;
    do {
      y = rng.uniform(-cyl.radius, cyl.radius);
      z = rng.uniform(-cyl.radius, cyl.radius);
    } while (y * y + z * z > cyl.radius * cyl.radius);
    p = {rng.uniform(0, cyl.length), y, z, rng.uniform(-vmax, vmax), rng.uniform(-vmax, vmax),
         rng.uniform(-vmax, vmax)};
  }
  return make_grains(b);
}

// A relaxed packing at volume fraction phi with small random velocities.
inline System relaxed_system(EngineParams p, double phi, double intruder_diameter, double vmax,
                             std::uint64_t seed) {
  const Cylinder& cyl = p.cylinder;
  const long n = grain_count(phi, cyl.radius, cyl.length, intruder_diameter);
  auto [g, in] = random_placement(cyl, n, intruder_diameter, seed);
  FireParams fp;
  fp.force_tolerance = 1e-4;
  fp.max_iterations = 2000;
  fire_minimize(cyl, g, in, fp);
  Rng rng(seed + 17);
  for (std::size_t i = 0; i < g.size(); ++i) {
    g.vx[i] = rng.uniform(-vmax, vmax);
    g.vy[i] = rng.uniform(-vmax, vmax);
    g.vz[i] = rng.uniform(-vmax, vmax);
  }
  return System(p, std::move(g), in);
}

}  // namespace gd::test
