#include "io/lammps_data.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "build_info.hpp"
#include "io/h5.hpp"
#include "io/pack_file.hpp"

namespace gd {

namespace {

constexpr double kDensity = 6.0 / std::numbers::pi;  // (pi/6) d^3 rho = d^3

// ---------------------------------------------------------------- writing

struct File {
  std::FILE* f = nullptr;
  ~File() {
    if (f) std::fclose(f);
  }
};

}  // namespace

void write_lammps_data(const std::string& path, const Packing& p, Overwrite policy,
                       const BumpyWall* wall) {
  Grains g;
  try {
    g = in_id_order(p.grains);
  } catch (const std::invalid_argument&) {
    throw h5::IoError(path + ": cannot write: the packing's grain ids are not 1..N");
  }
  const std::size_t n = g.size();
  const std::size_t nw = wall ? wall->size() : 0;
  const double R = p.cylinder.radius, L = p.cylinder.length;
  const double half = wall ? 2.0 * R : R;
  const Intruder& in = p.intruder;
  AtomicFile out(path, policy);
  {
    File file;
    file.f = std::fopen(out.temp_path().c_str(), "w");
    if (!file.f) throw h5::IoError(out.temp_path() + ": cannot open for writing");
    std::FILE* f = file.f;
    std::fprintf(f,
                 "LAMMPS data file (atom_style sphere) from granudrag %s: R = %.17g, Lx = %.17g, "
                 "D = %.17g, phi = %.17g, N = %zu, seed = %ld; grains type 1, intruder type 2%s\n\n",
                 build::version, R, L, in.diameter, p.phi, n, p.seed,
                 wall ? ", bumpy wall grains type 3" : "");
    std::fprintf(f, "%zu atoms\n%d atom types\n\n", n + 1 + nw, wall ? 3 : 2);
    std::fprintf(f, "0 %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\n", L, -half, half, -half,
                 half);
    std::fprintf(f, "Atoms # sphere\n\n");
    for (std::size_t i = 0; i < n; ++i)
      std::fprintf(f, "%d 1 1 %.17g %.17g %.17g %.17g 0 0 0\n", g.id[i], kDensity, g.x[i], g.y[i], g.z[i]);
    std::fprintf(f, "%zu 2 %.17g %.17g %.17g %.17g %.17g %lld 0 0\n", n + 1, in.diameter, kDensity, in.x, in.y,
                 in.z, in.image);
    for (std::size_t w = 0; w < nw; ++w)
      std::fprintf(f, "%zu 3 1 %.17g %.17g %.17g %.17g 0 0 0\n", n + 2 + w, kDensity, wall->x[w], wall->y[w],
                   wall->z[w]);
    std::fprintf(f, "\nVelocities\n\n");
    for (std::size_t i = 0; i < n; ++i)
      std::fprintf(f, "%d %.17g %.17g %.17g 0 0 0\n", g.id[i], g.vx[i], g.vy[i], g.vz[i]);
    std::fprintf(f, "%zu %.17g %.17g %.17g 0 0 0\n", n + 1, in.vx, in.vy, in.vz);
    for (std::size_t w = 0; w < nw; ++w) std::fprintf(f, "%zu 0 0 0 0 0 0\n", n + 2 + w);
    const bool bad = std::ferror(f) != 0;
    const int rc = std::fclose(f);
    file.f = nullptr;
    if (bad || rc != 0) throw h5::IoError(out.temp_path() + ": write failed");
  }
  out.commit();
}

// ---------------------------------------------------------------- reading

namespace {

struct Line {
  int number;                      // 1-based
  std::vector<std::string> words;  // after the comment is cut off
  std::string comment;             // what followed '#', trimmed
};

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

Line split(int number, const std::string& text) {
  Line l{number, {}, {}};
  std::string body = text;
  if (const auto h = text.find('#'); h != std::string::npos) {
    body = text.substr(0, h);
    l.comment = trim(std::string_view(text).substr(h + 1));
  }
  std::istringstream ss(body);
  for (std::string w; ss >> w;) l.words.push_back(w);
  return l;
}

std::string join(const std::vector<std::string>& w, std::size_t from = 0) {
  std::string s;
  for (std::size_t i = from; i < w.size(); ++i) s += (s.empty() ? "" : " ") + w[i];
  return s;
}

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw h5::IoError(path_ + ":" + std::to_string(line) + ": " + what);
  }

  double number(const Line& l, std::size_t i, const char* what) const {
    std::string_view s = l.words[i];
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty() || !std::isfinite(v))
      fail(l.number, "column " + std::to_string(i + 1) + " (" + what + ") is '" + l.words[i] +
                         "', not a finite number");
    return v;
  }

  long long integer(const Line& l, std::size_t i, const char* what) const {
    std::string_view s = l.words[i];
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty())
      fail(l.number, "column " + std::to_string(i + 1) + " (" + what + ") is '" + l.words[i] +
                         "', not an integer");
    return v;
  }

 private:
  std::string path_;
};

struct Section {
  Line heading;
  std::vector<Line> body;
};

bool starts_section(const Line& l) {
  return !l.words.empty() && std::isalpha(static_cast<unsigned char>(l.words[0][0]));
}

// The seed recorded in a granudrag comment line ("... seed = S"), if any.
long seed_from_title(const std::string& title) {
  if (title.find("granudrag") == std::string::npos) return 0;
  const auto at = title.find("seed = ");
  if (at == std::string::npos) return 0;
  long seed = 0;
  const char* b = title.data() + at + 7;
  std::from_chars(b, title.data() + title.size(), seed);
  return seed;
}

struct Atom {
  int line;
  long long id;
  int type;
  double diameter, density, x, y, z;
  long long ix = 0;
  double vx = 0, vy = 0, vz = 0;
  bool has_velocity = false;
};

}  // namespace

Packing read_lammps_data(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw h5::IoError(path + ": cannot open");
  std::vector<std::string> text;
  for (std::string s; std::getline(is, s);) text.push_back(s);
  if (is.bad()) throw h5::IoError(path + ": read error");
  const Reader rd(path);
  if (text.empty()) rd.fail(1, "empty file (a LAMMPS data file starts with a title line)");

  // The header: everything between the title line and the first section heading.
  std::optional<long long> natoms, ntypes;
  std::optional<std::pair<double, double>> xb, yb, zb;
  int xb_line = 0, yb_line = 0, zb_line = 0, natoms_line = 0;
  std::size_t k = 1;
  for (; k < text.size(); ++k) {
    const Line l = split(int(k + 1), text[k]);
    if (l.words.empty()) continue;
    if (starts_section(l)) break;
    const auto& w = l.words;
    const std::string kw = join(w, 1);
    if (kw == "atoms") {
      natoms = rd.integer(l, 0, "atom count");
      natoms_line = l.number;
    } else if (kw == "atom types") {
      ntypes = rd.integer(l, 0, "atom type count");
    } else if (w.size() == 4 && (join(w, 2) == "xlo xhi" || join(w, 2) == "ylo yhi" || join(w, 2) == "zlo zhi")) {
      const std::pair<double, double> b{rd.number(l, 0, "lower bound"), rd.number(l, 1, "upper bound")};
      if (!(b.second > b.first)) rd.fail(l.number, "box bounds '" + join(w) + "': upper not above lower");
      if (w[2] == "xlo") xb = b, xb_line = l.number;
      if (w[2] == "ylo") yb = b, yb_line = l.number;
      if (w[2] == "zlo") zb = b, zb_line = l.number;
    } else if (w.size() == 6 && join(w, 3) == "xy xz yz") {
      for (std::size_t i = 0; i < 3; ++i)
        if (rd.number(l, i, "tilt") != 0) rd.fail(l.number, "a triclinic box; the cylinder needs an orthogonal one");
    } else if (w.size() == 2 && (w[1] == "bonds" || w[1] == "angles" || w[1] == "dihedrals" ||
                                 w[1] == "impropers" || w[1] == "ellipsoids" || w[1] == "lines" ||
                                 w[1] == "triangles" || w[1] == "bodies")) {
      if (rd.integer(l, 0, "count") != 0) rd.fail(l.number, fmt::format("'{}': granudrag has no {}", join(w), w[1]));
    } else if (w.size() == 3 && w[2] == "types") {
      (void)rd.integer(l, 0, "type count");  // bond/angle/... types: harmless
    } else if (w.size() >= 2 && w[1] == "extra") {
      (void)rd.integer(l, 0, "count");
    } else {
      rd.fail(l.number, "unknown header line '" + join(w) + "'");
    }
  }
  const int header_end = int(std::min(k, text.size()) + 1);  // the line after the header
  if (!natoms) rd.fail(header_end, "the header has no 'N atoms' line");
  if (!ntypes) rd.fail(header_end, "the header has no 'N atom types' line");
  if (!xb) rd.fail(header_end, "the header has no 'xlo xhi' line");
  if (!yb) rd.fail(header_end, "the header has no 'ylo yhi' line");
  if (!zb) rd.fail(header_end, "the header has no 'zlo zhi' line");
  if (*natoms < 2) rd.fail(natoms_line, "need at least one grain and the intruder");
  if (!(xb->second > xb->first)) rd.fail(xb_line, "the box has xhi <= xlo");
  if (yb->first != -yb->second) rd.fail(yb_line, "the box is not symmetric in y (ylo must be -yhi)");
  if (zb->first != -zb->second) rd.fail(zb_line, "the box is not symmetric in z (zlo must be -zhi)");
  if (yb->second != zb->second)
    rd.fail(zb_line, "the box's y and z half-widths differ; the cylinder radius R needs ylo = zlo = -R, yhi = zhi = R");

  Cylinder cyl;
  cyl.radius = yb->second;
  cyl.length = xb->second - xb->first;
  const double xlo = xb->first;

  // The sections.
  std::map<std::string, Section> sections;
  for (; k < text.size();) {
    Section s{split(int(k + 1), text[k]), {}};
    const std::string name = join(s.heading.words);
    for (++k; k < text.size(); ++k) {
      Line l = split(int(k + 1), text[k]);
      if (l.words.empty()) continue;
      if (starts_section(l)) break;
      s.body.push_back(std::move(l));
    }
    if (name != "Atoms" && name != "Velocities" && name != "Masses" && name != "Pair Coeffs" &&
        name != "PairIJ Coeffs")
      rd.fail(s.heading.number, "section '" + name + "' is not supported (atom_style sphere, no bonds)");
    if (sections.count(name)) rd.fail(s.heading.number, "a second '" + name + "' section");
    sections.emplace(name, std::move(s));
  }
  if (!sections.count("Atoms")) rd.fail(int(text.size()), "no Atoms section");

  const Section& as = sections.at("Atoms");
  if (!as.heading.comment.empty() && as.heading.comment != "sphere")
    rd.fail(as.heading.number, "Atoms section of atom_style '" + as.heading.comment + "'; granudrag reads sphere");
  if ((long long)as.body.size() != *natoms)
    rd.fail(as.heading.number, "the Atoms section has " + std::to_string(as.body.size()) +
                                   " lines; the header (line " + std::to_string(natoms_line) + ") says " +
                                   std::to_string(*natoms) + " atoms");
  std::vector<Atom> atoms;
  atoms.reserve(as.body.size());
  std::map<long long, std::size_t> by_id;
  const std::size_t columns = as.body.front().words.size();
  for (const Line& l : as.body) {
    const std::size_t nw = l.words.size();
    if (nw != 7 && nw != 10)
      rd.fail(l.number, "an Atoms line has " + std::to_string(nw) +
                            " columns; atom_style sphere has 7 (id type diameter density x y z) or 10 "
                            "(and image flags ix iy iz)");
    if (nw != columns)
      rd.fail(l.number, "an Atoms line has " + std::to_string(nw) + " columns, the first one " +
                            std::to_string(columns));
    Atom a{};
    a.line = l.number;
    a.id = rd.integer(l, 0, "atom id");
    if (a.id < 1) rd.fail(l.number, "atom id " + std::to_string(a.id) + " is not positive");
    const long long type = rd.integer(l, 1, "atom type");
    if (type < 1 || type > *ntypes)
      rd.fail(l.number, "atom type " + std::to_string(type) + " outside 1.." + std::to_string(*ntypes));
    if (type != 1 && type != 2)
      rd.fail(l.number, "atom type " + std::to_string(type) + ": granudrag knows type 1 (grains) and 2 (the intruder)");
    a.type = int(type);
    a.diameter = rd.number(l, 2, "diameter");
    a.density = rd.number(l, 3, "density");
    a.x = rd.number(l, 4, "x");
    a.y = rd.number(l, 5, "y");
    a.z = rd.number(l, 6, "z");
    if (a.diameter <= 0) rd.fail(l.number, "diameter " + l.words[2] + " is not positive");
    if (a.density <= 0) rd.fail(l.number, "density " + l.words[3] + " is not positive");
    if (nw == 10) {
      a.ix = rd.integer(l, 7, "image flag ix");
      if (rd.integer(l, 8, "image flag iy") != 0 || rd.integer(l, 9, "image flag iz") != 0)
        rd.fail(l.number, "image flags iy, iz must be 0 (y and z are not periodic)");
    }
    if (a.type == 1) {
      if (std::abs(a.diameter - 1.0) > 1e-12)
        rd.fail(l.number, "a grain (type 1) of diameter " + l.words[2] + "; granudrag's grains have diameter 1");
      const double m = std::numbers::pi / 6.0 * a.diameter * a.diameter * a.diameter * a.density;
      if (std::abs(m - 1.0) > 1e-12)
        rd.fail(l.number, "a grain (type 1) of mass " + std::to_string(m) + " (density " + l.words[3] +
                              "); granudrag's grains have mass 1 (density 6/pi)");
    }
    if (std::hypot(a.y, a.z) > cyl.radius)
      rd.fail(l.number, "atom " + l.words[0] + " lies outside the cylinder (distance " +
                            std::to_string(std::hypot(a.y, a.z)) + " from the axis, R = " +
                            std::to_string(cyl.radius) + ")");
    if (!by_id.emplace(a.id, atoms.size()).second)
      rd.fail(l.number, "atom id " + l.words[0] + " appears twice (first at line " +
                            std::to_string(atoms[by_id.at(a.id)].line) + ")");
    atoms.push_back(a);
  }

  if (const auto it = sections.find("Velocities"); it != sections.end()) {
    const Section& vs = it->second;
    if ((long long)vs.body.size() != *natoms)
      rd.fail(vs.heading.number, "the Velocities section has " + std::to_string(vs.body.size()) +
                                     " lines; the header (line " + std::to_string(natoms_line) + ") says " +
                                     std::to_string(*natoms) + " atoms");
    for (const Line& l : vs.body) {
      if (l.words.size() != 7)
        rd.fail(l.number, "a Velocities line has " + std::to_string(l.words.size()) +
                              " columns; atom_style sphere has 7 (id vx vy vz wx wy wz)");
      const long long id = rd.integer(l, 0, "atom id");
      const auto at = by_id.find(id);
      if (at == by_id.end()) rd.fail(l.number, "velocity of atom " + l.words[0] + ", which the Atoms section lacks");
      Atom& a = atoms[at->second];
      if (a.has_velocity) rd.fail(l.number, "a second velocity for atom " + l.words[0]);
      a.vx = rd.number(l, 1, "vx");
      a.vy = rd.number(l, 2, "vy");
      a.vz = rd.number(l, 3, "vz");
      for (std::size_t i = 4; i < 7; ++i) (void)rd.number(l, i, "angular velocity");  // frictionless: unused
      a.has_velocity = true;
    }
  }

  // The intruder and the grains.
  const Atom* intruder = nullptr;
  std::vector<const Atom*> grains;
  for (const Atom& a : atoms) {
    if (a.type == 2) {
      if (intruder)
        rd.fail(a.line, "a second atom of type 2 (the first at line " + std::to_string(intruder->line) +
                            "); the intruder must be the only one");
      intruder = &a;
    } else {
      grains.push_back(&a);
    }
  }
  if (!intruder) rd.fail(as.heading.number, "no atom of type 2 (the intruder) in the Atoms section");
  std::sort(grains.begin(), grains.end(), [](const Atom* a, const Atom* b) { return a->id < b->id; });

  Packing p;
  p.source = path;
  p.cylinder = cyl;
  p.seed = seed_from_title(text[0]);
  const std::size_t n = grains.size();
  p.grains.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Atom& a = *grains[i];
    p.grains.x[i] = cyl.wrap(a.x - xlo);
    p.grains.y[i] = a.y;
    p.grains.z[i] = a.z;
    p.grains.vx[i] = a.vx;
    p.grains.vy[i] = a.vy;
    p.grains.vz[i] = a.vz;
    p.grains.id[i] = int(i + 1);
  }
  Intruder& in = p.intruder;
  const Atom& a = *intruder;
  const double x = a.x - xlo;
  in.x = cyl.wrap(x);
  in.image = a.ix + std::llround((x - in.x) / cyl.length);
  in.y = a.y;
  in.z = a.z;
  in.vx = a.vx;
  in.vy = a.vy;
  in.vz = a.vz;
  in.diameter = a.diameter;
  const double d3 = a.diameter * a.diameter * a.diameter;
  in.mass = std::abs(a.density / kDensity - 1.0) <= 1e-12 ? d3 : std::numbers::pi / 6.0 * d3 * a.density;
  p.phi = double(n) / (6.0 * cyl.radius * cyl.radius * cyl.length - d3);
  return p;
}

}  // namespace gd
