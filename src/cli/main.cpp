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

  gd::DemoOptions d;
  auto* demo = app.add_subcommand("demo", "relax a random packing and pull the intruder through it");
  demo->add_option("--phi", d.phi, "grain volume fraction")->capture_default_str()->check(CLI::Range(0.01, 0.74));
  demo->add_option("--D", d.intruder_diameter, "intruder diameter")->capture_default_str()->check(CLI::PositiveNumber);
  demo->add_option("--radius", d.radius, "cylinder radius")->capture_default_str()->check(CLI::PositiveNumber);
  demo->add_option("--length", d.length, "cylinder length (periodic)")->capture_default_str()->check(CLI::PositiveNumber);
  demo->add_option("--force", d.force, "external force on the intruder")->capture_default_str();
  demo->add_option("--zeta", d.zeta, "dashpot coefficient")->capture_default_str()->check(CLI::NonNegativeNumber);
  demo->add_option("--dt", d.dt, "time step")->capture_default_str()->check(CLI::PositiveNumber);
  demo->add_option("--skin", d.skin, "neighbour-list skin")->capture_default_str()->check(CLI::PositiveNumber);
  demo->add_option("--steps", d.steps, "time steps of the pull")->capture_default_str()->check(CLI::PositiveNumber);
  demo->add_option("--relax-steps", d.relax_steps, "damped relaxation steps at most")->capture_default_str();
  demo->add_option("--seed", d.seed, "random seed of the packing")->capture_default_str();
  demo->add_option("--threads", d.threads, "OpenMP threads (0: OMP_NUM_THREADS or all)")->capture_default_str();
  demo->add_option("--strategy", d.strategy, "pair-force strategy")->capture_default_str()->check(CLI::IsMember({"full", "half-buffers", "half-stored"}));

  std::string config_path;
  std::vector<std::string> overrides;
  auto* config = app.add_subcommand("config", "check a config file and print it resolved, with every default");
  config->add_option("CONFIG", config_path, "TOML config file")->required();
  config->add_option("--set", overrides, "override a key: section.key=value (repeatable)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kBadInput;
  }
  try {
    if (*demo) return gd::run_demo(d);
    if (*config) {
      std::fputs(gd::load_config(config_path, overrides).to_toml().c_str(), stdout);
      return 0;
    }
  } catch (const gd::ConfigError& e) {
    std::fprintf(stderr, "granudrag: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granudrag: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
