// LAMMPS data files (src/io/lammps_data.hpp): a packing written and read back is the same
// packing, bit for bit; the intruder's mass is D^3; malformed files are IoErrors that
// name the file and the line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/h5.hpp"
#include "io/lammps_data.hpp"
#include "io/pack_file.hpp"
#include "support.hpp"

namespace gd {
namespace {

namespace fs = std::filesystem;

class LammpsData : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("granudrag_lammps_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A small packing with awkward numbers: grains in a shuffled memory order, velocities,
  // an intruder off the axis that has wrapped twice.
  static Packing sample() {
    Packing p;
    p.cylinder = Cylinder{4.0, 12.0};
    const Cylinder& cyl = p.cylinder;
    p.grains = test::random_grains(Cylinder{3.4, 12.0}, 40, 0.3, 7);
    // Shuffle the memory order: slot s holds grain id order[s] + 1.
    std::vector<int> order(p.grains.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = int((i * 17) % order.size());
    Doubles scratch;
    Ints iscratch;
    p.grains.permute(order, scratch, iscratch);
    p.grains.x[3] = 0.0;                     // the edges of [0, Lx)
    p.grains.x[5] = std::nextafter(12.0, 0.0);
    p.grains.y[6] = 1.0 / 3.0;
    p.intruder = test::make_intruder(2.0, 11.9999999999, 0.1 / 7.0, -1e-300);
    p.intruder.image = 2;
    p.intruder.vx = 0.123456789012345678;
    p.intruder.vy = -1e-17;
    p.phi = double(p.grains.size()) / (6 * cyl.radius * cyl.radius * cyl.length - 8.0);
    p.seed = 987654321;
    return p;
  }

  void write_text(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }

  // A valid file with one grain and the intruder, lines numbered as in the comments.
  static std::string small_file() {
    return "title line\n"                           // 1
           "\n"                                     // 2
           "2 atoms\n"                              // 3
           "2 atom types\n"                         // 4
           "0 12 xlo xhi\n"                         // 5
           "-4 4 ylo yhi\n"                         // 6
           "-4 4 zlo zhi\n"                         // 7
           "\n"                                     // 8
           "Atoms # sphere\n"                       // 9
           "\n"                                     // 10
           "5 1 1 1.9098593171027440 1 2 0.5\n"     // 11
           "9 2 3 1.9098593171027440 6 0 0\n"       // 12
           "\n"                                     // 13
           "Velocities\n"                           // 14
           "\n"                                     // 15
           "5 0.1 0 0 0 0 0\n"                      // 16
           "9 0 0 0 0 0 0\n";                       // 17
  }

  // Expects reading `text` to fail with a message naming `line` and containing `what`.
  void expect_error(const std::string& text, int line, const std::string& what) {
    write_text("bad.data", text);
    try {
      (void)read_lammps_data(path("bad.data"));
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const h5::IoError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path("bad.data") + ":" + std::to_string(line) + ":"), std::string::npos) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  }

  static std::string replace(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  }

  fs::path dir_;
};

TEST_F(LammpsData, RoundTripIsExact) {
  const Packing p = sample();
  const std::string file = path("p.data");
  write_lammps_data(file, p, Overwrite::Refuse);
  const Packing q = read_lammps_data(file);
  const Grains g = in_id_order(p.grains);
  ASSERT_EQ(q.grains.size(), g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(q.grains.id[i], int(i + 1));
    EXPECT_EQ(q.grains.x[i], g.x[i]) << i;
    EXPECT_EQ(q.grains.y[i], g.y[i]) << i;
    EXPECT_EQ(q.grains.z[i], g.z[i]) << i;
    EXPECT_EQ(q.grains.vx[i], g.vx[i]) << i;
    EXPECT_EQ(q.grains.vy[i], g.vy[i]) << i;
    EXPECT_EQ(q.grains.vz[i], g.vz[i]) << i;
  }
  EXPECT_EQ(q.intruder.x, p.intruder.x);
  EXPECT_EQ(q.intruder.y, p.intruder.y);
  EXPECT_EQ(q.intruder.z, p.intruder.z);
  EXPECT_EQ(q.intruder.image, 2);
  EXPECT_EQ(q.intruder.vx, p.intruder.vx);
  EXPECT_EQ(q.intruder.vy, p.intruder.vy);
  EXPECT_EQ(q.intruder.vz, p.intruder.vz);
  EXPECT_EQ(q.intruder.diameter, 2.0);
  EXPECT_EQ(q.intruder.mass, 8.0);  // D^3 exactly, not (pi/6) D^3 (6/pi) rounded
  EXPECT_EQ(q.cylinder.radius, 4.0);
  EXPECT_EQ(q.cylinder.length, 12.0);
  EXPECT_EQ(q.phi, p.phi);  // docs/MODEL.md's formula from N, R, Lx, D
  EXPECT_EQ(q.seed, p.seed);
  EXPECT_EQ(q.source, file);

  // Written again, the file is the same byte for byte.
  write_lammps_data(path("q.data"), q, Overwrite::Refuse);
  std::stringstream a, b;
  a << std::ifstream(file).rdbuf();
  b << std::ifstream(path("q.data")).rdbuf();
  EXPECT_EQ(a.str(), b.str());
}

TEST_F(LammpsData, BumpyWallGrainsFollowAsType3) {
  const Packing p = sample();
  const BumpyWall wall = make_bumpy_wall(p.cylinder);
  write_lammps_data(path("smooth.data"), p, Overwrite::Refuse);
  write_lammps_data(path("bumpy.data"), p, Overwrite::Refuse, &wall);
  std::vector<std::string> smooth, bumpy;
  for (std::ifstream is(path("smooth.data")); std::getline(is, smooth.emplace_back());) {}
  for (std::ifstream is(path("bumpy.data")); std::getline(is, bumpy.emplace_back());) {}
  const std::size_t n = p.grains.size(), nw = wall.size();
  ASSERT_GT(nw, 0u);
  ASSERT_EQ(bumpy.size(), smooth.size() + 2 * nw);
  EXPECT_EQ(bumpy[2], std::to_string(n + 1 + nw) + " atoms");
  EXPECT_EQ(bumpy[3], "3 atom types");
  EXPECT_EQ(bumpy[6], "-8 8 ylo yhi");  // 2R: the wall grains' centres at R + 1/2 inside
  EXPECT_EQ(bumpy[7], "-8 8 zlo zhi");
  // The grains and the intruder as without the wall, then the wall grains at exactly
  // make_bumpy_wall's positions, at rest.
  const std::size_t atoms = 11;  // the first Atoms line
  for (std::size_t i = 0; i <= n; ++i) EXPECT_EQ(bumpy[atoms + i], smooth[atoms + i]) << i;
  for (std::size_t w = 0; w < nw; ++w) {
    std::istringstream line(bumpy[atoms + n + 1 + w]);
    long long id = 0, type = 0;
    double diameter = 0, density = 0, x = 0, y = 0, z = 0;
    line >> id >> type >> diameter >> density >> x >> y >> z;
    EXPECT_EQ(id, (long long)(n + 2 + w));
    EXPECT_EQ(type, 3);
    EXPECT_EQ(diameter, 1.0);
    EXPECT_EQ(x, wall.x[w]) << w;
    EXPECT_EQ(y, wall.y[w]) << w;
    EXPECT_EQ(z, wall.z[w]) << w;
    EXPECT_EQ(bumpy[atoms + 2 * (n + 1) + nw + 3 + w], std::to_string(n + 2 + w) + " 0 0 0 0 0 0") << w;
  }
  EXPECT_THROW((void)read_lammps_data(path("bumpy.data")), h5::IoError);  // granudrag has no type 3
}

TEST_F(LammpsData, RefusesToOverwriteUnlessAllowed) {
  const Packing p = sample();
  write_lammps_data(path("p.data"), p, Overwrite::Refuse);
  EXPECT_THROW(write_lammps_data(path("p.data"), p, Overwrite::Refuse), h5::IoError);
  EXPECT_NO_THROW(write_lammps_data(path("p.data"), p, Overwrite::Allow));
}

TEST_F(LammpsData, ReadsAHandWrittenFile) {
  write_text("ok.data", small_file());
  const Packing p = read_lammps_data(path("ok.data"));
  ASSERT_EQ(p.grains.size(), 1u);
  EXPECT_EQ(p.grains.id[0], 1);  // renumbered 1..N
  EXPECT_EQ(p.grains.vx[0], 0.1);
  EXPECT_EQ(p.intruder.x, 6.0);
  EXPECT_EQ(p.intruder.diameter, 3.0);
  EXPECT_EQ(p.intruder.mass, 27.0);
  EXPECT_EQ(p.seed, 0);
  EXPECT_DOUBLE_EQ(p.phi, 1.0 / (6 * 16 * 12 - 27));

  // Without velocities, with image flags and a comment after a number, and with the
  // grains beyond the periodic box: all at rest, x wrapped, the intruder's image counted.
  std::string t = small_file();
  t = t.substr(0, t.find("\nVelocities"));
  t = replace(t, "1 2 0.5\n", "-1 2 0.5 0 0 0  # a grain\n");
  t = replace(t, "6 0 0\n", "30 0 0 -1 0 0\n");
  write_text("ok2.data", t);
  const Packing q = read_lammps_data(path("ok2.data"));
  EXPECT_EQ(q.grains.x[0], 11.0);
  EXPECT_EQ(q.grains.vx[0], 0.0);
  EXPECT_EQ(q.intruder.x, 6.0);
  EXPECT_EQ(q.intruder.image, 1);  // 30 - 12 = 6 + 2 * 12, image -1 + 2
}

TEST_F(LammpsData, MalformedFilesNameTheLine) {
  const std::string ok = small_file();
  expect_error("", 1, "empty");
  expect_error(replace(ok, "2 atoms\n", ""), 8, "no 'N atoms'");
  expect_error(replace(ok, "-4 4 ylo yhi\n", "\n"), 9, "no 'ylo yhi'");
  expect_error(replace(ok, "-4 4 zlo zhi", "-4 5 zlo zhi"), 7, "not symmetric in z");
  expect_error(replace(ok, "-4 4 ylo yhi", "-3 4 ylo yhi"), 6, "not symmetric in y");
  expect_error(replace(ok, "-4 4 zlo zhi", "-5 5 zlo zhi"), 7, "half-widths differ");
  expect_error(replace(ok, "0 12 xlo xhi", "0 1x2 xlo xhi"), 5, "not a finite number");
  expect_error(replace(ok, "2 atom types", "2 atom typos"), 4, "unknown header line");
  expect_error(replace(ok, "2 atoms", "3 atoms"), 9, "has 2 lines; the header (line 3) says 3 atoms");
  expect_error(ok.substr(0, ok.find("Atoms")), 8, "no Atoms section");
  expect_error(replace(ok, "Atoms # sphere", "Atoms # atomic"), 9, "atom_style 'atomic'");
  expect_error(replace(ok, "1 2 0.5\n", "1 2\n"), 11, "has 6 columns");
  expect_error(replace(ok, "1 2 0.5\n", "1 abc 0.5\n"), 11, "column 6 (y) is 'abc'");
  expect_error(replace(ok, "1 2 0.5\n", "1 2 nan\n"), 11, "column 7 (z) is 'nan'");
  expect_error(replace(ok, "5 1 1 1.9", "5.5 1 1 1.9"), 11, "not an integer");
  expect_error(replace(ok, "5 1 1 1.9", "5 2 1 1.9"), 12, "a second atom of type 2 (the first at line 11)");
  expect_error(replace(ok, "9 2 3 1.9", "9 1 3 1.9"), 12, "diameter 3");
  expect_error(replace(ok, "9 2 3 1.9", "9 1 1 1.9"), 9, "no atom of type 2");
  expect_error(replace(ok, "9 2 3 1.9", "9 3 3 1.9"), 12, "outside 1..2");
  expect_error(replace(ok, "9 2 3 1.9", "5 2 3 1.9"), 12, "appears twice (first at line 11)");
  expect_error(replace(ok, "5 1 1 1.9098593171027440", "5 1 1 2"), 11, "mass");
  expect_error(replace(ok, "1 2 0.5\n", "1 4 0.5\n"), 11, "outside the cylinder");
  expect_error(replace(ok, "1 2 0.5\n", "1 2 0.5 0 0 0\n"), 12, "the first one 10");
  expect_error(replace(replace(ok, "1 2 0.5\n", "1 2 0.5 0 1 0\n"), "6 0 0\n", "6 0 0 0 0 0\n"), 11,
               "iy, iz must be 0");
  expect_error(replace(ok, "5 0.1 0 0 0 0 0", "5 0.1 0 0"), 16, "a Velocities line has 4 columns");
  expect_error(replace(ok, "5 0.1 0 0 0 0 0", "7 0.1 0 0 0 0 0"), 16, "which the Atoms section lacks");
  expect_error(replace(ok, "9 0 0 0 0 0 0\n", ""), 14, "the Velocities section has 1 lines");
  expect_error(ok + "\nBonds\n\n1 1 5 9\n", 19, "section 'Bonds' is not supported");
  expect_error(ok + "\nVelocities\n\n5 0 0 0 0 0 0\n9 0 0 0 0 0 0\n", 19, "a second 'Velocities' section");
  expect_error(replace(ok, "2 atom types", "2 atom types\n1 bonds"), 5, "granudrag has no bonds");
  expect_error(replace(ok, "2 atom types", "2 atom types\n0 0 0.5 xy xz yz"), 5, "triclinic");
}

}  // namespace
}  // namespace gd
