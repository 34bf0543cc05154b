// src/cli/main.cpp: the `granudrag` command line; one subcommand per job.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "config.hpp"
#include "demo.hpp"

namespace {
// Exit codes: 0 success, 1 runtime failure, 2 bad input (command line, config, files).
constexpr int kBadInput = 2;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"granudrag: drag on an intruder pulled through a frictionless granular packing"};
  app.set_version_flag("--version", std::string("granudrag ") + GRANUDRAG_VERSION);
  app.require_subcommand(1);

  std::string config_path;
  std::vector<std::string> overrides;
  long relax_steps = 3000;
  auto* demo = app.add_subcommand(
      "demo", "relax a random packing at the config's phi and pull the intruder through it");
  demo->add_option("CONFIG", config_path, "TOML config file (e.g. runs/demo.toml)")->required();
  demo->add_option("--set", overrides, "override a key: section.key=value (repeatable)");
  demo->add_option("--relax-steps", relax_steps, "damped relaxation steps at most")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);

  auto* config = app.add_subcommand("config", "check a config file and print it resolved, with every default");
  config->add_option("CONFIG", config_path, "TOML config file")->required();
  config->add_option("--set", overrides, "override a key: section.key=value (repeatable)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kBadInput;
  }
  try {
    if (*demo) return gd::run_demo(gd::load_config(config_path, overrides), relax_steps);
    if (*config) {
      std::fputs(gd::load_config(config_path, overrides).to_toml().c_str(), stdout);
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granudrag: error: %s\n", e.what());
    return dynamic_cast<const gd::ConfigError*>(&e) ? kBadInput : 1;
  }
  return 0;
}
