// src/cli/demo.hpp: `granudrag demo`, a pulled intruder on a freshly relaxed packing with
// every setting on the command line; the engine end to end, without files.
#pragma once
#include <cstdint>
#include <string>

namespace gd {

struct DemoOptions {
  double phi = 0.62;
  double intruder_diameter = 5.0;
  double radius = 7.5;
  double length = 60.0;
  double force = 0.5;
  double zeta = 0.1;
  double dt = 1e-3;
  double skin = 0.1;
  long steps = 20000;
  long relax_steps = 3000;
  std::uint64_t seed = 1;
  int threads = 0;
  std::string strategy = "half-stored";
};

int run_demo(const DemoOptions& o);

}  // namespace gd
