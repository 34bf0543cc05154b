// src/cli/analyze_command.hpp: `granudrag analyze RUN.h5 [--json]`.
#pragma once
#include <string>

namespace gd {
int analyze_command(const std::string& run_file, bool json);
}
