// src/cli/demo.hpp: `granudrag demo CONFIG`, a pulled intruder on a freshly relaxed
// random packing, reporting to the terminal only: the engine end to end, without files.
#pragma once
#include "config.hpp"

namespace gd {

int run_demo(const Config& c, long relax_steps);

}  // namespace gd
