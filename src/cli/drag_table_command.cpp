#include "cli/drag_table_command.hpp"

#include <fmt/core.h>

#include <cmath>
#include <filesystem>

#include "config/config.hpp"
#include "analysis/drag_fit.hpp"
#include "analysis/drag_table.hpp"
#include "io/h5.hpp"
#include "io/provenance.hpp"

namespace gd {

namespace fs = std::filesystem;

CLI::App* add_drag_table_subcommand(CLI::App& app, DragTableArgs& a) {
  auto* s = app.add_subcommand(
      "drag-table",
      "the drag law F_ex(V) of an ensemble of runs: one row per (phi, D, F_ex), mean V over "
      "seeds, models, and fits along each (phi, D) curve");
  s->add_option("RUN", a.inputs,
                "run files (HDF5) written by granudrag run: seeds x forces x (phi, D)")
      ->required();
  s->add_option("-o,--output", a.csv, "table to write (CSV)")->required();
  s->add_option("--h5", a.h5, "also write the table and the fits as HDF5 (/table, /fits, /inputs)");
  s->add_flag("--allow-mixed", a.allow_mixed,
              "tabulate runs of different models (k, zeta, dt, radius, ...)");
  s->add_flag("--allow-incomplete", a.allow_incomplete,
              "include runs that did not reach their last step");
  s->add_flag("--force", a.force, "replace the output files if they exist");
  s->add_option(
      "--log-window", a.log_window,
      "V window of the fit F = A + b ln V, VMIN,VMAX (default the paper's 10^-2.5,10^-1.5)");
  s->add_option("--log-c", a.log_c,
                "the fixed c at which a = A - b ln c is reported (default the paper's 0.80)");
  return s;
}

namespace {

FitOptions fit_options(const DragTableArgs& a) {
  FitOptions o;
  o.log_c = a.log_c;
  if (!(std::isfinite(a.log_c) && a.log_c > 0))
    throw ConfigError(fmt::format("--log-c: must be a positive number, got {}", a.log_c));
  if (!a.log_window.empty()) {
    const std::size_t comma = a.log_window.find(',');
    bool ok = comma != std::string::npos;
    try {
      std::size_t used = 0;
      if (ok) {
        o.log_V_min = std::stod(a.log_window.substr(0, comma), &used);
        ok = used == comma;
        const std::string rest = a.log_window.substr(comma + 1);
        o.log_V_max = std::stod(rest, &used);
        ok = ok && used == rest.size();
      }
    } catch (const std::exception&) {
      ok = false;
    }
    ok = ok && std::isfinite(o.log_V_min) && std::isfinite(o.log_V_max) && o.log_V_min > 0 &&
         o.log_V_min < o.log_V_max;
    if (!ok)
      throw ConfigError("--log-window: expected VMIN,VMAX with 0 < VMIN < VMAX, got '" +
                        a.log_window + "'");
  }
  return o;
}

// An output may not be one of the inputs, nor both outputs one file.
void check_outputs(const DragTableArgs& a) {
  std::error_code ec;
  for (const std::string& out : {a.csv, a.h5}) {
    if (out.empty()) continue;
    for (const std::string& in : a.inputs)
      if (fs::equivalent(out, in, ec)) throw h5::IoError(out + ": is also an input run file");
  }
  if (!a.h5.empty() && (a.h5 == a.csv || fs::equivalent(a.h5, a.csv, ec)))
    throw h5::IoError(a.h5 + ": the CSV and the HDF5 table cannot be the same file");
}

}  // namespace

int drag_table_command(const DragTableArgs& a, int argc, char** argv) {
  const FitOptions fo = fit_options(a);
  const Overwrite policy = a.force ? Overwrite::Allow : Overwrite::Refuse;
  check_outputs(a);
  // Refuse an existing output before reading anything; the check is repeated at writing.
  { AtomicFile probe(a.csv, policy); }
  if (!a.h5.empty()) {
    AtomicFile probe(a.h5, policy);
  }

  DragTableOptions opt;
  opt.allow_mixed = a.allow_mixed;
  opt.allow_incomplete = a.allow_incomplete;
  const DragTable t = build_drag_table(a.inputs, opt);
  const std::vector<CurveFit> fits = fit_curves(t, fo);

  fmt::print("granudrag drag-table: {} run file{}, {} row{}, {} curve{}\n\n", t.inputs.size(),
             t.inputs.size() == 1 ? "" : "s", t.rows.size(), t.rows.size() == 1 ? "" : "s",
             fits.size(), fits.size() == 1 ? "" : "s");
  fmt::print("{}", drag_table_text(t));
  fmt::print("{}", fits_text(fits));
  write_drag_table_csv(t, a.csv, policy);
  fmt::print("\nwrote {}", a.csv);
  if (!a.h5.empty()) {
    write_drag_table_h5(t, a.h5, policy, current_provenance(0, argc, argv),
                        [&](hid_t f) { write_fits(f, fits); });
    fmt::print(" and {}", a.h5);
  }
  fmt::print("\n");
  return 0;
}

}  // namespace gd
