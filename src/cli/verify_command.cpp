#include "cli/verify_command.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <vector>

#include "cli/common.hpp"
#include "config/config.hpp"
#include "cli/progress.hpp"
#include "io/run_file.hpp"
#include "kernels/state_hash.hpp"
#include "sim/system.hpp"

namespace gd {

namespace fs = std::filesystem;

CLI::App* add_verify_subcommand(CLI::App& app, VerifyArgs& a) {
  auto* c = app.add_subcommand(
      "verify",
      "rebuild a run from its recorded config and packing, run it to a recorded checkpoint and "
      "compare state hashes: does this build reproduce the run bit for bit? (exit 0 yes, 1 no, 2 bad input)");
  c->add_option("RUN", a.run_file, "run file (HDF5) written by granudrag run")->required()->check(CLI::ExistingFile);
  auto* k = c->add_option("--to-checkpoint", a.checkpoint,
                          "the recorded checkpoint to run to: 1, 2, ... or last (default: the first)");
  c->add_option("--steps", a.steps, "run to the recorded checkpoint at this step")->excludes(k);
  c->add_option("--threads", a.threads, "thread count (default: the run's)")->check(CLI::PositiveNumber);
  c->add_option("--packing", a.packing,
                "the run's packing file, where it is neither at its recorded path nor beside the run file");
  return c;
}

namespace {

// The packing file the run started from: --packing, the recorded path (as given, or
// relative to a folder above the run file: a sweep's runs name it relative to the
// workflow's output folder), or the same name beside the run file; empty when the run
// made its own packing.
std::string find_packing(const VerifyArgs& a, const Config& c) {
  if (!a.packing.empty()) {
    if (!fs::exists(a.packing)) throw ConfigError("--packing: file '" + a.packing + "' does not exist");
    return a.packing;
  }
  if (c.packing.from.empty()) return {};
  if (fs::exists(c.packing.from)) return c.packing.from;
  const fs::path recorded(c.packing.from), dir = fs::absolute(a.run_file).parent_path();
  if (recorded.is_relative())
    for (fs::path up = dir; !up.empty(); up = up.parent_path()) {
      if (fs::exists(up / recorded)) return (up / recorded).string();
      if (up == up.parent_path()) break;
    }
  const fs::path beside = dir / recorded.filename();
  if (fs::exists(beside)) return beside.string();
  throw ConfigError(fmt::format("{}: the run started from the packing '{}', found neither there nor beside "
                                "the run file; give it with --packing",
                                a.run_file, c.packing.from));
}

// The recorded checkpoints; a file from before they were recorded offers its end.
std::vector<CheckpointRecord> recorded_points(const RunRecord& r, const std::string& path) {
  if (!r.checkpoints.empty()) return r.checkpoints;
  if (r.status.state_hash.empty() || r.status.steps_done <= 0)
    throw ConfigError(path + ": no checkpoint is recorded: nothing to verify against");
  fmt::print("note: {} records no checkpoint table (written before it existed): verifying its last state\n", path);
  return {{r.status.steps_done, parse_hash_hex(r.status.state_hash), int(r.status.threads)}};
}

std::size_t chosen_point(const VerifyArgs& a, const std::vector<CheckpointRecord>& points) {
  auto steps_list = [&] {
    std::string s;
    for (std::size_t i = 0; i < points.size() && i < 12; ++i) s += (i ? ", " : "") + std::to_string(points[i].step);
    return s + (points.size() > 12 ? ", ..." : "");
  };
  if (a.steps >= 0) {
    for (std::size_t i = 0; i < points.size(); ++i)
      if (points[i].step == a.steps) return i;
    throw ConfigError(fmt::format("--steps {}: no checkpoint recorded at that step (recorded: {})", a.steps, steps_list()));
  }
  if (a.checkpoint.empty()) return 0;
  if (a.checkpoint == "last") return points.size() - 1;
  std::size_t k = 0;
  try {
    k = std::stoul(a.checkpoint);
  } catch (const std::exception&) {
  }
  if (k < 1 || k > points.size())
    throw ConfigError(fmt::format("--to-checkpoint {}: the run records checkpoints 1 to {} (steps {}), or last",
                                  a.checkpoint, points.size(), steps_list()));
  return k - 1;
}

// What differs between the build that wrote the run and this one.
std::vector<std::string> build_differences(const Provenance& run, const Provenance& now) {
  std::vector<std::string> d;
  auto cmp = [&](const char* what, const std::string& a, const std::string& b) {
    if (a != b) d.push_back(fmt::format("{}: '{}' (run) vs '{}' (this build)", what, a, b));
  };
  cmp("version", run.version, now.version);
  cmp("compiler", run.compiler, now.compiler);
  cmp("flags", run.flags, now.flags);
  cmp("build type", run.build_type, now.build_type);
  cmp("host", run.host, now.host);
  return d;
}

// Whether a force path gives the same bits at every thread count (bench/LOG.md,
// tests/test_determinism.cpp).
bool same_bits_any_threads(const std::string& path) { return path != "half-buffers"; }

}  // namespace

int verify_command(const VerifyArgs& a, int argc, char** argv) {
  const RunRecord rec = read_run(a.run_file);
  Config c = parse_stored_config(rec.config_toml, a.run_file + ":/parameters/config");
  const std::vector<CheckpointRecord> points = recorded_points(rec, a.run_file);
  const std::size_t target = chosen_point(a, points);
  const int threads = a.threads > 0 ? a.threads : std::max(1, points.front().threads);
  omp_set_num_threads(threads);
  const std::string force_path = rec.status.force_path.empty() ? kForcePath : rec.status.force_path;
  fmt::print("granudrag verify {}: phi = {}, D = {}, F_ex = {}, N = {}; force path {}, threads {}\n", a.run_file,
             c.system.phi, c.system.intruder_diameter, c.drive.force, rec.status.n, force_path, threads);

  const std::string packing = find_packing(a, c);
  c.packing.from = packing;
  Provenance now = current_provenance(threads, argc, argv);
  Packing pk = starting_packing(c, now);
  System sys(c.engine_params(), std::move(pk.grains), pk.intruder);
  const std::string initial = hash_hex(sys.hash());
  const std::string origin = packing.empty() ? "the packing made again from the config" : "the packing " + packing;
  const std::vector<std::string> diffs = build_differences(rec.provenance, now);
  auto print_build = [&] {
    if (diffs.empty()) fmt::print("  build: the same version, compiler, flags and host as the run's\n");
    for (const std::string& d : diffs) fmt::print("  build differs, {}\n", d);
  };
  if (rec.status.initial_hash.empty()) {
    fmt::print("  initial state {} from {} (the run file does not record its own to compare)\n", initial, origin);
  } else if (initial != rec.status.initial_hash && !packing.empty()) {
    throw ConfigError(fmt::format("{}: {} gives the initial state hash {}, the run started from {}: it is not "
                                  "this run's packing",
                                  a.run_file, origin, initial, rec.status.initial_hash));
  } else if (initial != rec.status.initial_hash) {
    // The run made its packing itself: the energy minimisation is the first thing compared.
    print_build();
    fmt::print("NOT reproduced: {} has the initial state hash {}, the run started from {} (FIRE ran "
               "differently here)\n",
               origin, initial, rec.status.initial_hash);
    return 1;
  } else {
    fmt::print("  initial state {} from {}: as the run's\n", initial, origin);
  }

  const auto other = std::find_if(points.begin(), points.begin() + long(target) + 1,
                                  [&](const CheckpointRecord& p) { return p.threads != threads; });
  if (other != points.begin() + long(target) + 1)
    fmt::print("  the run wrote checkpoints at {} threads, this check runs at {}: the {} force path {}\n",
               other->threads, threads, force_path,
               same_bits_any_threads(force_path)
                   ? "promises the same bits at any thread count, so they must agree"
                   : "sums per-thread buffers in thread order, so other thread counts give other bits: a "
                     "difference is expected, not a fault");

  Progress bar("verify", points[target].step);
  bar.update(0);
  std::optional<std::size_t> failed;
  for (std::size_t i = 0; i <= target && !failed; ++i) {
    while (sys.steps() < points[i].step) {
      sys.advance(std::min<long>(points[i].step - sys.steps(), 5000));
      bar.update(sys.steps(), fmt::format("checkpoint {} of {}", i + 1, target + 1));
    }
    if (sys.hash() != points[i].state_hash) failed = i;
  }
  bar.finish();
  for (std::size_t i = 0; i < (failed ? *failed : target + 1); ++i)
    fmt::print("  checkpoint {}, step {}: {} reproduced\n", i + 1, points[i].step, hash_hex(points[i].state_hash));
  print_build();
  if (failed) {
    const CheckpointRecord& p = points[*failed];
    fmt::print("NOT reproduced: at checkpoint {} (step {}) this build gives {}, the run recorded {} ({} threads "
               "then, {} now){}\n",
               *failed + 1, p.step, hash_hex(sys.hash()), hash_hex(p.state_hash), p.threads, threads,
               diffs.empty() ? "" : "; the build differences above are the first suspects");
    return 1;
  }
  fmt::print("reproduced: the state at checkpoint {} of {} (step {}) has the recorded hash {} ({:.1f} s)\n",
             target + 1, points.size(), points[target].step, hash_hex(points[target].state_hash), bar.elapsed());
  return 0;
}

}  // namespace gd
