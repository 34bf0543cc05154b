#include "analysis/drag_table.hpp"

#include "analysis/frame.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include "io/h5.hpp"
#include "config/keys.hpp"
#include "sim/models.hpp"
#include "io/run_file.hpp"
#include "analysis/summary.hpp"

namespace gd {

namespace fs = std::filesystem;

const char* const kDragTableColumns[kDragTableColumnCount] = {"phi",
                                           "D",
                                           "F_ex",
                                           "n_seeds",
                                           "V",
                                           "V_err",
                                           "F_c",
                                           "F_c_err",
                                           "drag_normalised",
                                           "collision_model_F",
                                           "linear_law_F",
                                           "restitution",
                                           "zeta",
                                           "k",
                                           "V_lab",
                                           "V_lab_err",
                                           "restitution_intruder",
                                           "collision_model_F_intruder_e",
                                           "linear_law_F_intruder_e",
                                           "V_run",
                                           "V_run_err",
                                           "V_lab_run",
                                           "V_lab_run_err",
                                           "friction",
                                           "gravity",
                                           "dt",
                                           "counterforce"};
const char* const kDragTableTextColumns[kDragTableTextColumnCount] = {"wall", "wall_contact", "protocol"};

double normalised_drag(double F, double D, double phi) {
  const double m0 = D * D * D;
  const double mr = m0 / (m0 + 1.0);
  return F / (mr * (D + 1.0) * (D + 1.0) * phi);
}

namespace {

// The value of a key as the config file writes it, for messages ("" for an unknown key).
std::string value_of(const Config& c, const std::string& key) {
  const ConfigKey* k = find_config_key(key);
  if (!k) return "";
  Config copy = c;
  return value_text(k->bind(copy));
}

std::string differences_text(const Config& a, const Config& b,
                             const std::vector<std::string>& keys) {
  std::string s;
  for (const std::string& k : keys) {
    if (!s.empty()) s += ", ";
    const std::string va = value_of(a, k), vb = value_of(b, k);
    s += va.empty() ? k : fmt::format("{} ({} vs {})", k, va, vb);
  }
  return s;
}

double mean(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return s / double(x.size());
}

// Standard error of the mean over the entries: s / sqrt(n), s with n - 1.
double standard_error(const std::vector<double>& x) {
  const double m = mean(x);
  double ss = 0;
  for (double v : x) ss += (v - m) * (v - m);
  const double n = double(x.size());
  return std::sqrt(ss / (n - 1) / n);
}

// One speed of a row: the mean over its runs, with the run's own block error for one run
// and the seeds' standard error for several.
MeanError over_seeds(const std::vector<DragInput>& in, const std::vector<std::size_t>& idx,
                     MeanError DragInput::*speed) {
  std::vector<double> v;
  for (std::size_t i : idx) v.push_back((in[i].*speed).mean);
  MeanError m;
  m.mean = mean(v);
  m.error = idx.size() == 1 ? (in[idx[0]].*speed).error : standard_error(v);
  m.converged = idx.size() > 1 || (in[idx[0]].*speed).converged;
  return m;
}

std::string g10(double v) { return fmt::format("{:.10g}", v); }

}  // namespace

// The physics is what the keys of role `model` (keys.cpp) set.
std::vector<std::string> model_differences(const Config& a, const Config& b) {
  std::vector<std::string> keys;
  for (const std::string& k : differing_keys(a, b))
    if (key_has_role(k, role::model)) keys.push_back(k);
  return keys;
}

DragTable build_drag_table(const std::vector<std::string>& paths, const DragTableOptions& opt) {
  if (paths.empty()) throw DragTableError("drag table: no run files given");
  DragTable t;
  std::vector<Config> configs;
  for (const std::string& path : paths) {
    const RunRecord r = read_run(path);
    const Config c = parse_stored_config(r.config_toml, path + ":/parameters/config");
    if (!r.status.complete && !opt.allow_incomplete)
      throw DragTableError(
          fmt::format("{}: incomplete run ({} of {} steps); pass --allow-incomplete "
                      "to include it",
                      path, r.status.steps_done, r.status.steps_total));
    const Frames frames = intruder_frames(r, c.drive.counterforce);
    const RunSummary s = summarize(r, frames, c.output.sample_every, c.contact.k, c.contact.zeta);
    if (s.steady_samples < 2)
      throw DragTableError(
          fmt::format("{}: too few samples ({}) for a steady-state V", path, s.samples));
    DragInput in;
    in.path = path;
    in.state_hash = r.status.state_hash;
    in.file_hash = file_hash(path);
    in.phi = r.status.phi, in.D = r.status.diameter, in.F_ex = r.status.force;
    in.k = c.contact.k, in.zeta = c.contact.zeta;
    in.seed = c.run.seed;
    in.packing_from = c.packing.from;
    in.complete = r.status.complete;
    in.V = s.V.mean, in.V_err = s.V.error, in.V_err_converged = s.V.converged;
    in.V_lab = s.V_lab.mean, in.V_lab_err = s.V_lab.error;
    in.V_run = s.V_run, in.V_lab_run = s.V_lab_run;
    in.Fc = s.Fc.mean, in.Fc_err = s.Fc.error;
    const Vec3& g = c.drive.gravity;
    in.model = {c.contact.friction, std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]), c.run.dt,
                c.drive.counterforce, c.system.wall, c.system.wall_contact, c.packing.protocol};
    if (!r.status.complete)
      t.notes.push_back(fmt::format("{}: incomplete run ({} of {} steps) included", path,
                                    r.status.steps_done, r.status.steps_total));
    if (!s.record_ok)
      t.notes.push_back(path + ": its samples are not at steps 0, s, 2s, ... each once");
    t.inputs.push_back(std::move(in));
    configs.push_back(c);
  }

  // One model: every run against the first. Accepted differences are noted once per key,
  // with the values seen and the first pair of files that differ in it.
  struct Mixed {
    std::string key, example;
    std::vector<std::string> values;
  };
  std::vector<Mixed> mixed;
  // The cylinder is part of a (phi, D) system (docs/MODEL.md: R 15, Lx 120 for D = 10), so its
  // size is compared with the first run of the same (phi, D) only; the rest of the model
  // with the first run of all.
  auto is_size = [](const std::string& k) { return k == "system.radius" || k == "system.length"; };
  for (std::size_t i = 1; i < configs.size(); ++i) {
    std::vector<std::string> keys = model_differences(configs[0], configs[i]);
    std::erase_if(keys, is_size);
    std::size_t first = 0;
    while (t.inputs[first].phi != t.inputs[i].phi || t.inputs[first].D != t.inputs[i].D) ++first;
    for (const std::string& k : model_differences(configs[first], configs[i]))
      if (is_size(k)) keys.push_back(k);
    if (keys.empty()) continue;
    const std::size_t ref = std::all_of(keys.begin(), keys.end(), is_size) ? first : 0;
    if (!opt.allow_mixed)
      throw DragTableError(fmt::format(
          "runs of different models: '{}' and '{}' differ in {}; pass --allow-mixed to tabulate "
          "them together",
          paths[ref], paths[i], differences_text(configs[ref], configs[i], keys)));
    for (const std::string& k : keys) {
      auto m = std::find_if(mixed.begin(), mixed.end(), [&](const Mixed& x) { return x.key == k; });
      if (m == mixed.end()) {
        mixed.push_back(
            {k, fmt::format("'{}' and '{}'", paths[0], paths[i]), {value_of(configs[0], k)}});
        m = mixed.end() - 1;
      }
      const std::string v = value_of(configs[i], k);
      if (std::find(m->values.begin(), m->values.end(), v) == m->values.end())
        m->values.push_back(v);
    }
  }
  for (const Mixed& m : mixed) {
    std::string values;
    for (const std::string& v : m.values) values += (values.empty() ? "" : ", ") + v;
    t.notes.push_back(
        fmt::format("runs of different models accepted (--allow-mixed): {}{} ({} first differ)",
                    m.key, values.empty() || m.values[0].empty() ? "" : " = " + values, m.example));
  }

  // Accepted differences besides the contact law and the cylinder (which go with the
  // rows' own columns) split the rows too: each input's variant names its values.
  for (std::size_t i = 0; i < t.inputs.size(); ++i)
    for (const Mixed& m : mixed) {
      if (m.key == "contact.k" || m.key == "contact.zeta" || is_size(m.key)) continue;
      const std::string v = value_of(configs[i], m.key);
      std::string& label = t.inputs[i].variant;
      label += (label.empty() ? "" : " ") + m.key + "=" + (v.empty() ? "?" : v);
    }

  // Rows: (phi, D, k, zeta, variant, F_ex); the map keeps them sorted.
  using Key = std::tuple<double, double, double, double, std::string, double>;
  std::map<Key, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < t.inputs.size(); ++i) {
    const DragInput& in = t.inputs[i];
    groups[Key{in.phi, in.D, in.k, in.zeta, in.variant, in.F_ex}].push_back(i);
  }
  std::map<std::pair<double, double>, int> laws;
  int unconverged = 0;  // single-seed rows whose block error did not converge
  for (auto& [key, idx] : groups) {
    const auto& [phi, D, k, zeta, variant, F] = key;
    laws[{k, zeta}] = 1;
    for (std::size_t a = 0; a < idx.size(); ++a)
      for (std::size_t b = a + 1; b < idx.size(); ++b) {
        const DragInput &x = t.inputs[idx[a]], &y = t.inputs[idx[b]];
        if (x.seed == y.seed && x.packing_from == y.packing_from)
          throw DragTableError(fmt::format(
              "'{}' and '{}' are the same ensemble member (phi {}, D {}, F_ex {}, seed {}{}): each "
              "seed may appear once per row",
              x.path, y.path, phi, D, F, x.seed,
              x.packing_from.empty() ? "" : ", packing " + x.packing_from));
      }
    DragRow row;
    row.phi = phi, row.D = D, row.F_ex = F, row.k = k, row.zeta = zeta, row.variant = variant;
    row.model = t.inputs[idx[0]].model;
    row.n_seeds = long(idx.size());
    row.inputs = idx;
    std::vector<double> V, Fc, V_lab;
    for (std::size_t i : idx) {
      V.push_back(t.inputs[i].V);
      V_lab.push_back(t.inputs[i].V_lab);
      Fc.push_back(t.inputs[i].Fc);
      row.converged = row.converged && t.inputs[i].V_err_converged;
      t.inputs[i].row = t.rows.size();
    }
    row.V = mean(V);
    row.V_lab = mean(V_lab);
    row.Fc = mean(Fc);
    if (idx.size() == 1) {
      row.from_blocking = true;
      row.V_err = t.inputs[idx[0]].V_err;
      row.V_lab_err = t.inputs[idx[0]].V_lab_err;
      row.Fc_err = t.inputs[idx[0]].Fc_err;
      unconverged += !row.converged;
    } else {
      row.V_err = standard_error(V);
      row.V_lab_err = standard_error(V_lab);
      row.Fc_err = standard_error(Fc);
    }
    row.V_run = over_seeds(t.inputs, idx, &DragInput::V_run);
    row.V_lab_run = over_seeds(t.inputs, idx, &DragInput::V_lab_run);
    row.drag_normalised = normalised_drag(F, D, phi);
    row.models = drag_models(ContactLaw{k, zeta}, D, phi, row.V);
    t.rows.push_back(std::move(row));
  }
  if (unconverged)
    t.notes.push_back(
        fmt::format("{} row{} with one seed: the run's block-averaging error of V did not "
                    "converge (marked *!; run longer or add seeds)",
                    unconverged, unconverged == 1 ? "" : "s"));
  t.several_laws = laws.size() > 1;
  return t;
}

namespace {

// The columns of a row as numbers, in kDragTableColumns order.
std::vector<double> row_values(const DragRow& r) {
  return {r.phi,
          r.D,
          r.F_ex,
          double(r.n_seeds),
          r.V,
          r.V_err,
          r.Fc,
          r.Fc_err,
          r.drag_normalised,
          r.models.collision,
          r.models.linear,
          r.models.restitution,
          r.zeta,
          r.k,
          r.V_lab,
          r.V_lab_err,
          r.models.restitution_intruder,
          r.models.collision_intruder,
          r.models.linear_intruder,
          r.V_run.mean,
          r.V_run.error,
          r.V_lab_run.mean,
          r.V_lab_run.error,
          r.model.friction,
          r.model.gravity,
          r.model.dt,
          double(r.model.counterforce)};
}

std::vector<std::string> row_texts(const DragRow& r) {
  return {r.model.wall, r.model.wall_contact, r.model.protocol};
}

}  // namespace

void write_drag_table_csv(const DragTable& t, const std::string& path, Overwrite policy) {
  AtomicFile out(path, policy);
  {
    std::ofstream f(out.temp_path());
    if (!f) throw h5::IoError(path + ": cannot write (" + out.temp_path() + ")");
    for (int c = 0; c < kDragTableColumnCount; ++c) f << (c ? "," : "") << kDragTableColumns[c];
    for (const char* c : kDragTableTextColumns) f << ',' << c;
    f << ",variant\n";
    for (const DragRow& r : t.rows) {
      const std::vector<double> v = row_values(r);
      for (int c = 0; c < kDragTableColumnCount; ++c)
        f << (c ? "," : "") << (c == 3 ? std::to_string(r.n_seeds) : g10(v[c]));
      for (const std::string& w : row_texts(r)) f << ',' << w;  // key choices: plain words
      f << ',' << r.variant << '\n';  // key=value words: no commas or quotes
    }
    f.close();
    if (!f) throw h5::IoError(path + ": write failed (" + out.temp_path() + ")");
  }
  out.commit();
}

void write_drag_table_h5(const DragTable& t, const std::string& path, Overwrite policy,
                         Provenance prov, const std::function<void(hid_t)>& more) {
  AtomicFile out(path, policy);
  {
    h5::Handle f = h5::create_file(out.temp_path());
    h5::set_attr(f, "creator", std::string("granudrag ") + prov.version + " drag-table");
    h5::Handle table = h5::create_group(f, "table");
    h5::set_attr(table, "rows",
                 std::string("one per (phi, D, F_ex) [and (k, zeta) with --allow-mixed], "
                             "sorted by phi, D, k, zeta, F_ex"));
    h5::set_attr(table, "V",
                 std::string("mean over seeds of each run's steady-state V (MSER-5 cut)"));
    h5::set_attr(table, "V_err",
                 std::string("standard error of the mean over seeds (s / sqrt(n)); with "
                             "one seed the run's block-averaging error "
                             "(V_err_from_blocking = 1)"));
    h5::set_attr(table, "drag_normalised",
                 std::string("F_ex / (m_r (D + 1)^2 phi), m_r = D^3 / (D^3 + 1)"));
    std::string cols;
    for (int c = 0; c < kDragTableColumnCount; ++c) cols += std::string(c ? "," : "") + kDragTableColumns[c];
    h5::set_attr(table, "columns", cols);
    for (int c = 0; c < kDragTableColumnCount; ++c) {
      if (c == 3) {
        std::vector<std::int64_t> n;
        for (const DragRow& r : t.rows) n.push_back(r.n_seeds);
        h5::write(table, "n_seeds", n, false);
        continue;
      }
      std::vector<double> col;
      for (const DragRow& r : t.rows) col.push_back(row_values(r)[c]);
      h5::write(table, kDragTableColumns[c], col, false);
    }
    std::vector<std::int64_t> blocking, converged;
    for (const DragRow& r : t.rows)
      blocking.push_back(r.from_blocking), converged.push_back(r.converged);
    h5::write(table, "V_err_from_blocking", blocking, false);
    for (int c = 0; c < kDragTableTextColumnCount; ++c) {
      std::string lines;
      for (const DragRow& r : t.rows) lines += row_texts(r)[c] + "\n";
      h5::write_string(table, kDragTableTextColumns[c], lines);
    }
    std::string variants;
    for (const DragRow& r : t.rows) variants += r.variant + "\n";
    h5::write_string(table, "variant", variants);
    h5::write(table, "converged", converged, false);

    h5::Handle inputs = h5::create_group(f, "inputs");
    std::string files, hashes;
    std::vector<std::int64_t> row;
    for (const DragInput& in : t.inputs) {
      files += in.path + "\n";
      hashes += in.state_hash + "\n";
      row.push_back(std::int64_t(in.row));
      prov.inputs.emplace_back(in.path, in.file_hash);
    }
    h5::write_string(inputs, "files", files);
    h5::write_string(inputs, "state_hashes", hashes);
    h5::write(inputs, "row", row, false);
    h5::set_attr(inputs, "layout",
                 std::string("files and state_hashes: one per line, in input order; "
                             "row: the table row each input went into"));
    std::string notes;
    for (const std::string& n : t.notes) notes += n + "\n";
    h5::set_attr(table, "notes", notes);
    write_provenance(f, prov);
    if (more) more(f);
    h5::flush(f);
  }
  out.commit();
}

std::string drag_table_text(const DragTable& t) {
  std::vector<std::string> head = {
      "phi",       "D",      "F_ex", "n", "V", "V_err", "<F_c>", "F_c_err", "F/(m_r(D+1)^2 phi)",
      "collision", "linear", "e", "V_lab"};
  if (t.several_laws) head.insert(head.end(), {"zeta", "k"});
  const bool variants =
      std::any_of(t.rows.begin(), t.rows.end(), [](const DragRow& r) { return !r.variant.empty(); });
  if (variants) head.push_back("variant");
  std::vector<std::vector<std::string>> cells{head};
  bool marked = false;
  for (const DragRow& r : t.rows) {
    const char* mark = r.from_blocking ? (r.converged ? "*" : "*!") : "";
    marked = marked || r.from_blocking;
    std::vector<std::string> c = {fmt::format("{}", r.phi),
                                  fmt::format("{}", r.D),
                                  fmt::format("{}", r.F_ex),
                                  fmt::format("{}", r.n_seeds),
                                  fmt::format("{:.5g}", r.V),
                                  fmt::format("{:.2g}{}", r.V_err, mark),
                                  fmt::format("{:.5g}", r.Fc),
                                  fmt::format("{:.2g}{}", r.Fc_err, mark),
                                  fmt::format("{:.5g}", r.drag_normalised),
                                  fmt::format("{:.4g}", r.models.collision),
                                  fmt::format("{:.4g}", r.models.linear),
                                  fmt::format("{:.3f}", r.models.restitution),
                                  fmt::format("{:.5g}", r.V_lab)};
    if (t.several_laws) c.insert(c.end(), {fmt::format("{}", r.zeta), fmt::format("{}", r.k)});
    if (variants) c.push_back(r.variant);
    cells.push_back(std::move(c));
  }
  std::vector<std::size_t> width(head.size(), 0);
  for (const auto& row : cells)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::string o;
  for (const auto& row : cells) {
    for (std::size_t c = 0; c < row.size(); ++c)
      o += fmt::format("{}{:>{}}", c ? "  " : "", row[c], width[c]);
    o += '\n';
  }
  if (!t.several_laws && !t.rows.empty())
    o += fmt::format("contact law k = {}, zeta = {}; ", t.rows[0].k, t.rows[0].zeta);
  o += "V_err, F_c_err: standard error over seeds";
  if (marked) o += "; * one seed: the run's block-averaging error (*! not converged)";
  o += "\nV: relative to the grains' centre of mass (the packing's frame); V_lab: the lab frame\n"
       "collision, linear: the models' F at the row's V; e: grain-pair restitution (the paper's)\n";
  for (const std::string& n : t.notes) o += "note: " + n + "\n";
  return o;
}

}  // namespace gd
