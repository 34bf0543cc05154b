// src/cli/pack_command.hpp: `granudrag pack CONFIG -o PACK.h5`.
#pragma once
#include <string>

#include "config/config.hpp"

namespace gd {
int pack_command(const Config& c, const std::string& out, bool force, int argc, char** argv);
}
