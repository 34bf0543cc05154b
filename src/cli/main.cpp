// src/cli/main.cpp: the `granudrag` command line; one subcommand per job.
#include <CLI/CLI.hpp>

#include "demo.hpp"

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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*demo) return gd::run_demo(d);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granudrag: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
