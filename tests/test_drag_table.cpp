// The drag table (src/analysis/drag_table.hpp) on a tiny sweep of run files written with
// RunWriter from synthetic samples of known V: the rows, the means and standard errors
// over seeds, the single-seed block error, the refusal of mixed models, of unfinished
// runs and of an ensemble member counted twice, and the CSV and HDF5 forms.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "config/config.hpp"
#include "analysis/drag_fit.hpp"
#include "analysis/drag_table.hpp"
#include "analysis/frame.hpp"
#include "io/h5.hpp"
#include "sim/models.hpp"
#include "setup/rng.hpp"
#include "io/run_file.hpp"
#include "io/run_writer.hpp"
#include "analysis/summary.hpp"
#include "kernels/state_hash.hpp"
#include "support.hpp"

namespace gd {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

struct Planted {
  double phi = 0.6, D = 2, F = 0.1;
  long seed = 1;
  double V = 0.01, Fc = 0.05;
  double noise = 0;  // standard deviation of the interval velocities and of F_c
  bool complete = true;
  std::vector<std::string> sets;  // extra config overrides
  // A start-up: the first `startup_intervals` intervals at `startup_V` instead of V.
  long startup_intervals = 0;
  double startup_V = 0;
};

// A run file whose intruder moves at exactly V (plus white noise of the given size on
// each interval velocity): 400 samples every 10 steps of dt = 1e-3.
std::string write_run(const TempDir& tmp, const std::string& name, const Planted& p) {
  std::vector<std::string> sets = {
      "system.phi=" + std::to_string(p.phi), "system.intruder_diameter=" + std::to_string(p.D),
      "drive.force=" + std::to_string(p.F), "run.seed=" + std::to_string(p.seed)};
  sets.insert(sets.end(), p.sets.begin(), p.sets.end());
  const Config c = parse_config(
      "[system]\nphi = 0.6\nradius = 4\nlength = 12\n[drive]\nforce = 0.1\n"
      "[run]\nsteps = 4000\n[output]\nsample_every = 10\n",
      "test", sets);
  const std::string path = tmp.file(name);
  RunWriter w(path, Overwrite::Refuse, false);
  Rng rng(std::uint64_t(p.seed) * 7919 + std::uint64_t(p.F * 1e6));
  auto gauss = [&] { return rng.gaussian(); };
  const long n = 400, every = c.output.sample_every;
  const double dt = c.run.dt;
  double x = 0;
  for (long k = 0; k < n; ++k) {
    Sample s;
    s.step = k * every;
    s.time = double(s.step) * dt;
    if (k > 0) x += ((k <= p.startup_intervals ? p.startup_V : p.V) + p.noise * gauss()) * double(every) * dt;
    s.pos[0] = x;
    s.vel[0] = p.V;
    s.fc = p.Fc + p.noise * gauss();
    w.add(s);
  }
  RunStatus st;
  st.phi = c.system.phi, st.diameter = c.system.intruder_diameter, st.force = c.drive.force;
  st.n = 1;
  st.steps_total = c.total_steps();
  st.steps_done = p.complete ? st.steps_total : (n - 1) * every;
  st.complete = p.complete;
  st.state_hash = hash_hex(std::hash<std::string>{}(name));  // one per file
  st.threads = 1;
  RestartState r;
  r.grains.resize(1);
  r.ref_x.resize(1), r.ref_y.resize(1), r.ref_z.resize(1);
  w.commit(st, r, c.to_toml(), current_provenance(1));
  return path;
}

double mean3(double a, double b, double c) { return (a + b + c) / 3; }
double se3(double a, double b, double c) {
  const double m = mean3(a, b, c);
  return std::sqrt(((a - m) * (a - m) + (b - m) * (b - m) + (c - m) * (c - m)) / 2 / 3);
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> l;
  for (std::string s; std::getline(in, s);) l.push_back(s);
  return l;
}

std::string message_of(const std::vector<std::string>& paths, const DragTableOptions& opt) {
  try {
    build_drag_table(paths, opt);
  } catch (const DragTableError& e) {
    return e.what();
  }
  return "";
}

// An intruder that travels at 0.5 for 40 of its 399 intervals and then stops: the steady
// window (MSER) sees the arrest, V = 0; the whole-run average is the start-up's travel over
// the run's duration, 0.5 x 40 / 399, in both frames (the planted grains stay at rest).
TEST(DragTable, WholeRunAverageKeepsTheStartUp) {
  TempDir tmp;
  Planted p;
  p.V = 0, p.noise = 0, p.startup_intervals = 40, p.startup_V = 0.5;
  const DragTable t = build_drag_table({write_run(tmp, "arrest.h5", p)});
  ASSERT_EQ(t.rows.size(), 1u);
  const DragRow& r = t.rows[0];
  EXPECT_EQ(r.V, 0.0);
  EXPECT_NEAR(r.V_run.mean, 0.5 * 40 / 399, 1e-12);
  EXPECT_NEAR(r.V_lab_run.mean, 0.5 * 40 / 399, 1e-12);
  EXPECT_GT(r.V_run.error, 0.0);
}

TEST(DragTable, RowsMeansAndStandardErrorsOverSeeds) {
  TempDir tmp;
  // (phi 0.6, D 2): F 0.1 and 0.2 with three seeds each; (phi 0.6, D 3): F 0.1, one seed.
  const double V1[3] = {0.010, 0.012, 0.011}, V2[3] = {0.030, 0.027, 0.035};
  const double C1[3] = {0.05, 0.06, 0.04}, C2[3] = {0.15, 0.16, 0.17};
  std::vector<std::string> paths;
  for (int s = 0; s < 3; ++s) {  // given out of order: the table sorts
    Planted p;
    p.seed = s + 1;
    p.F = 0.2, p.V = V2[s], p.Fc = C2[s];
    paths.push_back(write_run(tmp, "b" + std::to_string(s) + ".h5", p));
    p.F = 0.1, p.V = V1[s], p.Fc = C1[s];
    paths.push_back(write_run(tmp, "a" + std::to_string(s) + ".h5", p));
  }
  Planted one;
  one.D = 3, one.V = 0.004, one.Fc = 0.02, one.noise = 0.002;
  paths.push_back(write_run(tmp, "c.h5", one));

  const DragTable t = build_drag_table(paths);
  ASSERT_EQ(t.rows.size(), 3u);
  ASSERT_EQ(t.inputs.size(), 7u);
  EXPECT_FALSE(t.several_laws);
  const DragRow &r1 = t.rows[0], &r2 = t.rows[1], &r3 = t.rows[2];
  EXPECT_EQ(r1.D, 2.0);
  EXPECT_EQ(r1.F_ex, 0.1);
  EXPECT_EQ(r2.F_ex, 0.2);
  EXPECT_EQ(r3.D, 3.0);
  EXPECT_EQ(r1.n_seeds, 3);
  EXPECT_EQ(r3.n_seeds, 1);
  EXPECT_NEAR(r1.V, mean3(V1[0], V1[1], V1[2]), 1e-14);
  EXPECT_NEAR(r1.V_err, se3(V1[0], V1[1], V1[2]), 1e-14);
  EXPECT_NEAR(r2.V, mean3(V2[0], V2[1], V2[2]), 1e-14);
  EXPECT_NEAR(r2.V_err, se3(V2[0], V2[1], V2[2]), 1e-14);
  EXPECT_NEAR(r1.Fc, mean3(C1[0], C1[1], C1[2]), 1e-14);
  EXPECT_NEAR(r1.Fc_err, se3(C1[0], C1[1], C1[2]), 1e-14);
  EXPECT_NEAR(r2.Fc_err, se3(C2[0], C2[1], C2[2]), 1e-14);
  EXPECT_FALSE(r1.from_blocking);
  // One seed: the run's own block-averaging errors, flagged.
  EXPECT_TRUE(r3.from_blocking);
  // Planted: interval velocities 0.004 plus white noise of 0.002, F_c 0.02 plus 0.002, 399
  // intervals, of which the steady state keeps at least half (MSER never cuts more). So
  // the standard error of either mean is 0.002 / sqrt(n) with 200 <= n <= 399: between
  // 1.0e-4 and 1.42e-4 (measured: 1.02e-4 and 1.19e-4); the block estimate may stray from
  // it by its own scatter (about 10% with the hundreds of blocks white noise allows), hence
  // the bounds below, which an error off by a factor of 2 does not meet.
  const double se_lo = 0.002 / std::sqrt(399.0), se_hi = 0.002 / std::sqrt(200.0);
  std::printf("single seed: V_err %.3g, Fc_err %.3g (standard errors %.3g to %.3g)\n", r3.V_err, r3.Fc_err, se_lo, se_hi);
  EXPECT_GT(r3.V_err, 0.6 * se_lo);
  EXPECT_LT(r3.V_err, 1.3 * se_hi);
  EXPECT_GT(r3.Fc_err, 0.6 * se_lo);
  EXPECT_LT(r3.Fc_err, 1.3 * se_hi);
  EXPECT_NEAR(r3.V, 0.004, 4 * se_hi);  // 4 true standard errors, not the estimate's
  EXPECT_NEAR(r3.Fc, 0.02, 4 * se_hi);
  // F / (m_r (D + 1)^2 phi): D = 2 gives m_r (D + 1)^2 = 8, D = 3 gives 27/28 16.
  EXPECT_NEAR(r1.drag_normalised, 0.1 / (8 * 0.6), 1e-15);
  EXPECT_NEAR(r3.drag_normalised, 0.1 / (27.0 / 28 * 16 * 0.6), 1e-15);
  // The models at the row's V, in closed form: the paper's e is a grain pair's (mu = 1/2,
  // w0^2 = 2, g = zeta), the variant's the intruder pair's (mu = m_r = 8/9).
  const double e = std::exp(-M_PI * 0.1 / std::sqrt(2.0 - 0.01));
  const double mr = 8.0 / 9.0, gi = 0.1 / (2 * mr), ei = std::exp(-M_PI * gi / std::sqrt(1 / mr - gi * gi));
  EXPECT_NEAR(e, 0.80, 0.005);
  EXPECT_NEAR(r1.models.restitution, e, 1e-14);
  EXPECT_NEAR(r1.models.restitution_intruder, ei, 1e-14);
  EXPECT_NEAR(r1.models.collision, (1 + e) * mr * 9 * 0.6 * r1.V * r1.V, 1e-15);
  EXPECT_NEAR(r1.models.linear, 0.1 / (1 - e) * mr * 9 * 0.6 * r1.V, 1e-15);
  EXPECT_NEAR(r1.models.collision_intruder, (1 + ei) * mr * 9 * 0.6 * r1.V * r1.V, 1e-15);
  EXPECT_NEAR(r1.models.linear_intruder, 0.1 / (1 - ei) * mr * 9 * 0.6 * r1.V, 1e-15);
  EXPECT_EQ(r1.V_lab, r1.V);  // the planted runs' grains stay at rest
  EXPECT_EQ(r1.k, 1.0);
  EXPECT_EQ(r1.zeta, 0.1);
  for (std::size_t i : r2.inputs) EXPECT_EQ(t.inputs[i].row, 1u);
  EXPECT_EQ(t.inputs[0].path, paths[0]);

  // CSV: the header and one line per row.
  const std::string csv = tmp.file("table.csv");
  write_drag_table_csv(t, csv, Overwrite::Refuse);
  const std::vector<std::string> l = lines_of(csv);
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0],
            "phi,D,F_ex,n_seeds,V,V_err,F_c,F_c_err,drag_normalised,collision_model_F,linear_law_F,"
            "restitution,zeta,k,V_lab,V_lab_err,restitution_intruder,collision_model_F_intruder_e,"
            "linear_law_F_intruder_e,V_run,V_run_err,V_lab_run,V_lab_run_err,friction,gravity,dt,"
            "counterforce,wall,wall_contact,protocol,variant");
  EXPECT_EQ(l[1].rfind("0.6,2,0.1,3,0.011,", 0), 0u) << l[1];
  EXPECT_EQ(l[3].rfind("0.6,3,0.1,1,", 0), 0u) << l[3];
  EXPECT_THROW(write_drag_table_csv(t, csv, Overwrite::Refuse), h5::IoError);
  EXPECT_NO_THROW(write_drag_table_csv(t, csv, Overwrite::Allow));

  // HDF5: the columns, the inputs with their state hashes, the fits.
  const std::string h5path = tmp.file("table.h5");
  const std::vector<CurveFit> fits = fit_curves(t);
  write_drag_table_h5(t, h5path, Overwrite::Refuse, current_provenance(1),
                      [&](hid_t f) { write_fits(f, fits); });
  h5::Handle f = h5::open_file(h5path);
  const std::vector<double> V = h5::read<double>(f, "table/V");
  ASSERT_EQ(V.size(), 3u);
  EXPECT_EQ(V[1], r2.V);
  EXPECT_EQ(h5::read<double>(f, "table/friction"), (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(h5::read<std::int64_t>(f, "table/n_seeds"), (std::vector<std::int64_t>{3, 3, 1}));
  EXPECT_EQ(h5::read<std::int64_t>(f, "table/V_err_from_blocking"),
            (std::vector<std::int64_t>{0, 0, 1}));
  for (const char* col : kDragTableColumns)
    EXPECT_TRUE(h5::exists(f, std::string("table/") + col)) << col;
  std::istringstream files(h5::read_string(f, "inputs/files")),
      hashes(h5::read_string(f, "inputs/state_hashes"));
  std::string line;
  std::getline(files, line);
  EXPECT_EQ(line, paths[0]);
  std::getline(hashes, line);
  EXPECT_EQ(line, hash_hex(std::hash<std::string>{}("b0.h5")));
  ASSERT_TRUE(h5::exists(f, "fits/phi0.6_D2"));
  ASSERT_TRUE(h5::exists(f, "fits/phi0.6_D3"));
  h5::Handle g = h5::open_group(f, "fits/phi0.6_D2");
  EXPECT_EQ(h5::read<double>(g, "local_exponent").size(), 2u);
  EXPECT_EQ(h5::read<std::int64_t>(g, "rows"), (std::vector<std::int64_t>{0, 1}));
  EXPECT_EQ(h5::attr_double(g, "log_c"), 0.8);
  EXPECT_NE(h5::attr_string(g, "log_note").find("not separately identifiable"), std::string::npos);
  EXPECT_TRUE(h5::has_attr(g, "crossover_V_err"));
}

TEST(DragTable, RunsOfDifferentModelsAreRefusedNamingTheKeyUnlessAllowed) {
  TempDir tmp;
  Planted p;
  const std::string a = write_run(tmp, "a.h5", p);
  p.seed = 2;
  p.sets = {"contact.zeta=0.2"};
  const std::string b = write_run(tmp, "b.h5", p);
  p.seed = 3;
  p.sets = {"run.dt=0.0005"};
  const std::string c = write_run(tmp, "c.h5", p);

  const std::string m = message_of({a, b}, {});
  EXPECT_NE(m.find("contact.zeta"), std::string::npos) << m;
  EXPECT_NE(m.find("0.1 vs 0.2"), std::string::npos) << m;
  EXPECT_NE(m.find(a), std::string::npos) << m;
  EXPECT_NE(m.find(b), std::string::npos) << m;
  EXPECT_NE(m.find("--allow-mixed"), std::string::npos) << m;
  EXPECT_NE(message_of({a, c}, {}).find("run.dt"), std::string::npos);

  DragTableOptions allow;
  allow.allow_mixed = true;
  const DragTable t = build_drag_table({a, b, c}, allow);
  // Split by contact law (each row's models use its own zeta) and by dt, a variant.
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_TRUE(t.several_laws);
  EXPECT_EQ(t.rows[0].zeta, 0.1);
  EXPECT_EQ(t.rows[0].n_seeds, 1);
  EXPECT_EQ(t.rows[0].variant, "run.dt=0.0005");
  EXPECT_EQ(t.rows[1].zeta, 0.1);
  EXPECT_EQ(t.rows[1].variant, "run.dt=0.001");
  EXPECT_EQ(t.rows[2].zeta, 0.2);
  // Each accepted difference is noted (the zeta 0.2 row, a single noise-free run, may add
  // a note on its unconverged block error).
  ASSERT_GE(t.notes.size(), 2u);
  EXPECT_NE(t.notes[0].find("contact.zeta"), std::string::npos) << t.notes[0];
  EXPECT_NE(t.notes[0].find("--allow-mixed"), std::string::npos) << t.notes[0];
  EXPECT_NE(t.notes[1].find("run.dt"), std::string::npos) << t.notes[1];
  const std::vector<DragCurve> curves = drag_curves(t);
  ASSERT_EQ(curves.size(), 3u);
  EXPECT_EQ(curves[0].name, "phi0.6_D2_k1_zeta0.1_run.dt_0.0005");
}

TEST(DragTable, KeysThatDoNotChangeThePhysicsMayDiffer) {
  TempDir tmp;
  Planted p;
  const std::string a = write_run(tmp, "a.h5", p);
  p.seed = 2;
  p.sets = {"engine.skin=0.2", "run.threads=1", "output.checkpoint_every=5",
            "packing.tolerance=1e-6", "run.steps=5000"};
  const std::string b = write_run(tmp, "b.h5", p);
  const DragTable t = build_drag_table({a, b});
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].n_seeds, 2);
  EXPECT_TRUE(t.notes.empty());

  Config x = parse_config("[system]\nphi = 0.6\n[drive]\nforce = 0.1\n[run]\nsteps = 10\n", "x");
  Config y = x;
  y.system.phi = 0.62, y.system.intruder_diameter = 3, y.drive.force = 0.5, y.run.seed = 9;
  y.output.sample_every = 7, y.packing.from = "p.h5", y.engine.skin = 0.3;
  EXPECT_TRUE(model_differences(x, y).empty());
  y.system.radius = 8, y.contact.k = 2;
  EXPECT_EQ(model_differences(x, y), (std::vector<std::string>{"system.radius", "contact.k"}));
}

TEST(DragTable, TheCylinderMayDifferBetweenSystemsButNotWithinOne) {
  // docs/MODEL.md: D = 10 runs in R 15, Lx 120, the others in R 7.5, Lx 60; one table holds both.
  TempDir tmp;
  Planted small, big;
  big.D = 3;
  big.sets = {"system.radius=6", "system.length=20"};
  const std::string a = write_run(tmp, "a.h5", small), b = write_run(tmp, "b.h5", big);
  EXPECT_EQ(message_of({a, b}, {}), "");
  Planted other = small;  // same (phi, D) as a, another cylinder
  other.seed = 2;
  other.sets = {"system.radius=6"};
  const std::string c = write_run(tmp, "c.h5", other);
  const std::string m = message_of({a, b, c}, {});
  EXPECT_NE(m.find("system.radius"), std::string::npos) << m;
  EXPECT_NE(m.find("a.h5"), std::string::npos) << m;
}

TEST(DragTable, IncompleteRunsAndRepeatedSeedsAreRefused) {
  TempDir tmp;
  Planted p;
  const std::string a = write_run(tmp, "a.h5", p);
  p.seed = 2;
  p.complete = false;
  const std::string b = write_run(tmp, "b.h5", p);
  const std::string m = message_of({a, b}, {});
  EXPECT_NE(m.find(b), std::string::npos) << m;
  EXPECT_NE(m.find("--allow-incomplete"), std::string::npos) << m;
  DragTableOptions allow;
  allow.allow_incomplete = true;
  const DragTable t = build_drag_table({a, b}, allow);
  EXPECT_EQ(t.rows.at(0).n_seeds, 2);
  ASSERT_EQ(t.notes.size(), 1u);
  EXPECT_NE(t.notes[0].find("incomplete"), std::string::npos);

  p.seed = 1;
  p.complete = true;
  const std::string c = write_run(tmp, "c.h5", p);  // seed 1 again at the same (phi, D, F_ex)
  const std::string d = message_of({a, c}, {});
  EXPECT_NE(d.find("same ensemble member"), std::string::npos) << d;
  // A different packing makes it another member.
  p.sets = {"packing.from=other.h5"};
  const std::string e = write_run(tmp, "e.h5", p);
  EXPECT_EQ(build_drag_table({a, e}).rows.at(0).n_seeds, 2);
  EXPECT_THROW(build_drag_table({}), DragTableError);
}

}  // namespace
}  // namespace gd
