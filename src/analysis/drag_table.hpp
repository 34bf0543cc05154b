// src/analysis/drag_table.hpp: the drag law as a table, from an ensemble of run files
// (seeds x forces x (phi, D)): one row per (phi, D, F_ex), with the ensemble mean of V,
// its error, <F_c>, the normalised drag and both models' predictions at the row's V.
// Owns the grouping of runs into rows, the refusal of runs of different models or
// unfinished runs, and the table's CSV, HDF5 and text forms. The fits along each
// (phi, D) curve are in drag_fit.hpp.
//
// Definitions:
// - A run's V, V_err, <F_c>, F_c_err are those of summarize() (summary.hpp): the steady
//   state by MSER-5, errors by block averaging.
// - Row V = mean over the row's runs (seeds) of their V; V_err = the standard error of
//   that mean over seeds, s / sqrt(n) with s the sample standard deviation (n - 1). The
//   same for <F_c>. With one seed there is no spread: V_err and F_c_err are then that
//   run's own block-averaging errors, and the row says so (`from_blocking`; n_seeds = 1
//   in the CSV; `converged` tells whether that error reached its plateau).
// - The drag is F = F_ex (steady state). Normalised drag F / (m_r (D + d)^2 phi) with
//   d = m = 1 (grain diameter and mass), m0 = D^3, m_r = m0 m / (m0 + m): the collision
//   model is then (1 + e) V^2 and the linear law zeta / (1 - e) V.
// - V is the intruder's speed relative to the grains' centre of mass (frame.hpp); V_lab,
//   V_lab_err the same for the lab frame. V_run and V_lab_run (with errors) are the two
//   frames averaged over the whole run from t = 0 instead of the steady window, over
//   seeds as V.
// - Model predictions (models.hpp) at the row's V with e the grain-pair restitution (the
//   paper's), and with the intruder-grain e in the *_intruder_e columns.
// - One model: runs go into one table only when their resolved configs
//   (/parameters/config) agree on every key that changes the physics: all keys except
//   system.phi and system.intruder_diameter (they label the rows), drive.force,
//   run.steps, run.duration, run.seed, run.threads, output.*, packing.* and engine.*
//   (skin and force strategy change the cost, not the trajectory's physics). Otherwise
//   DragTableError naming both files and the key, unless allow_mixed; then rows are
//   also split by the contact law (k, zeta), so each row's predictions use its own law,
//   and by the other differing keys (run.dt, drive.counterforce, ...: DragRow::variant).
// - Two runs of one row with the same seed and the same packing.from are the same
//   ensemble member counted twice: refused.
#pragma once
#include <hdf5.h>

#include <functional>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "analysis/blocking.hpp"
#include "config/config.hpp"
#include "sim/models.hpp"
#include "io/provenance.hpp"

namespace gd {

// Bad input to the table (mixed models, unfinished or duplicated runs): a ConfigError,
// so the CLI ends with exit code 2.
struct DragTableError : ConfigError {
  using ConfigError::ConfigError;
};

struct DragTableOptions {
  bool allow_mixed = false;       // tabulate runs of different models together
  bool allow_incomplete = false;  // include runs that did not reach their last step
};

// The model keys a row is told apart by besides k and zeta, as columns (the variant names
// only those that differ between the table's runs; these are every row's values).
struct RowModel {
  double friction = 0;   // contact.friction (Coulomb's mu)
  double gravity = 0;    // |drive.gravity|
  double dt = 0;         // run.dt
  bool counterforce = false;
  std::string wall, wall_contact, protocol;  // system.wall, system.wall_contact, packing.protocol
};

// One input run file.
struct DragInput {
  std::string path, state_hash, file_hash;
  double phi = 0, D = 0, F_ex = 0, k = 0, zeta = 0;
  long seed = 0;
  std::string packing_from;
  bool complete = false;
  double V = 0, V_err = 0, Fc = 0, Fc_err = 0;
  double V_lab = 0, V_lab_err = 0;
  MeanError V_run, V_lab_run;  // the whole run from t = 0 (summary.hpp)
  bool V_err_converged = false;
  std::string variant;  // the accepted model differences, "key=value ..." (DragRow::variant)
  RowModel model;
  std::size_t row = 0;  // the table row it went into
};

struct DragRow {
  double phi = 0, D = 0, F_ex = 0;
  long n_seeds = 0;
  double V = 0, V_err = 0, Fc = 0, Fc_err = 0;
  bool from_blocking = false;  // one seed: the errors are the run's block-averaging errors
  bool converged = true;       // every run's block error reached its plateau
  double V_lab = 0, V_lab_err = 0;
  MeanError V_run, V_lab_run;  // over the ensemble, as V
  double drag_normalised = 0;
  DragModels models;  // at V
  double zeta = 0, k = 0;
  // With --allow-mixed, the values of the accepted model differences other than k, zeta
  // and the cylinder ("run.dt=0.002 drive.counterforce=true"), "" otherwise: rows of
  // different variants are kept apart.
  std::string variant;
  RowModel model;  // the same for every run of the row
  std::vector<std::size_t> inputs;  // indices into DragTable::inputs
};

struct DragTable {
  std::vector<DragRow> rows;  // sorted by (phi, D, k, zeta, F_ex)
  std::vector<DragInput> inputs;
  std::vector<std::string> notes;  // mixed keys accepted, unconverged single-seed errors, ...
  bool several_laws = false;       // the rows hold more than one (k, zeta)
};

// F / (m_r (D + 1)^2 phi), m_r = D^3 / (D^3 + 1).
double normalised_drag(double F, double D, double phi);

// The keys of differing_keys(a, b) that change the physics (see above).
std::vector<std::string> model_differences(const Config& a, const Config& b);

// Reads, summarises and groups the runs. Throws DragTableError (bad combination of
// runs), h5::IoError (unreadable file) or ConfigError (a run's stored config).
DragTable build_drag_table(const std::vector<std::string>& paths, const DragTableOptions& opt = {});

// The CSV's numeric columns, in order; then the text columns kDragTableTextColumns
// (wall, wall_contact, protocol) and `variant`.
inline constexpr int kDragTableColumnCount = 27;
extern const char* const kDragTableColumns[kDragTableColumnCount];
inline constexpr int kDragTableTextColumnCount = 3;
extern const char* const kDragTableTextColumns[kDragTableTextColumnCount];

// CSV: a header line with kDragTableColumns, kDragTableTextColumns and `variant`, one line
// per row (%.10g; the text columns as words). Atomic.
void write_drag_table_csv(const DragTable& t, const std::string& path, Overwrite policy);
// HDF5: /table/<column> (1-D, one per numeric CSV column; the text columns and the variant
// as one string, a line per row) + /table/V_err_from_blocking and
// /table/converged (0/1); /inputs/{files, state_hashes} (one per line, input order) and
// /inputs/row; /provenance (with the inputs' file hashes). `more` adds groups to the
// open file before it is committed (the fits). Atomic.
void write_drag_table_h5(const DragTable& t, const std::string& path, Overwrite policy,
                         Provenance prov, const std::function<void(hid_t)>& more = {});
// The table as aligned text, single-seed rows marked.
std::string drag_table_text(const DragTable& t);

}  // namespace gd
