// src/sim/engine_params.hpp: what a System is built from, as plain data. Its values come
// from the config (Config::engine_params(); the defaults live in src/config/keys.cpp
// alone), or are set by hand where a packing or a test builds a System itself.
#pragma once
#include <array>

#include "kernels/contact_law.hpp"
#include "kernels/geometry.hpp"

namespace gd {

struct EngineParams {
  Cylinder cylinder;
  ContactLaw law;
  double dt = 0.0;    // run.dt
  double skin = 0.0;  // engine.skin
  double external_force = 0.0;  // along +x, on the intruder
  // The momentum-conserving drive: -external_force / N along x on every grain as well,
  // so the total force is zero and the system's centre of mass stays at rest.
  bool counterforce = false;
  bool hold_intruder = false;   // intruder fixed in place (packing preparation)
  // Gravity: the weight m g on every grain (mass 1) and on the intruder (mass m0).
  std::array<double, 3> gravity{0.0, 0.0, 0.0};
  // The wall: smooth (radial forces only) or lined with fixed grains (bumpy_wall.hpp). The
  // intruder meets the smooth wall at radius R in both cases.
  enum class Wall { Smooth, Bumpy } wall = Wall::Smooth;
  // Where the fused passes write the next state: Auto streams it to memory past the
  // caches once the arrays a step reads (System::memory_bytes()) outgrow kStreamFloor;
  // Cached or Streamed fix it. The trajectory is the same in every case.
  enum class Stores { Auto, Cached, Streamed } stores = Stores::Auto;
};

}  // namespace gd
