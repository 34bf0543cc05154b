// src/cli/config_command.hpp: `granudrag config CONFIG [--set ...]` (check a config, print
// it resolved with every default) and `granudrag config --keys [--json]` (every key the
// config may hold: its type, default, range, roles and description, from the table of
// src/config/keys.hpp; --json for scripts such as python/granudrag_tools/sweeps.py).
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace gd {

struct ConfigArgs {
  std::string config;
  std::vector<std::string> overrides;
  bool keys = false;
  bool json = false;
};

CLI::App* add_config_subcommand(CLI::App& app, ConfigArgs& args);

// --keys --json: a JSON array, one object per key in table order:
//   {"key": "run.dt", "type": "float" | "integer" | "boolean" | "string",
//    "default": 0.001 (null for a required key), "required": false,
//    "min": 0.0, "max": null, "min_exclusive": true, "max_exclusive": false   (numbers)
//    "choices": ["full", ...]                                    (strings with a list)
//    "relation": "..."                                (a condition on other keys too)
//    "roles": ["model", ...], "description": "..."}
// Throws ConfigError for a bad config.
int config_command(const ConfigArgs& args);

// The listings themselves.
std::string keys_text();
std::string keys_json();

}  // namespace gd
