// The XDMF description of a run's snapshots (src/io/xdmf.hpp): well-formed XML, one grid
// per frame in each temporal collection, hyperslabs that point at the frames, atomic and
// refusing to overwrite when asked to.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/h5.hpp"
#include "io/xdmf.hpp"
#include "support.hpp"

namespace gd {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

// The snapshot part of a run file's layout (run_file.hpp), `frames` frames of n grains.
void write_snapshots(const std::string& path, hsize_t frames, hsize_t n) {
  h5::Handle f = h5::create_file(path);
  std::vector<double> g(frames * n * 3), in(frames * 3), t(frames);
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = 0.001 * double(i);
  for (hsize_t k = 0; k < frames; ++k) t[k] = 0.5 * double(k);
  for (const char* e : {"particles/grains/position", "particles/grains/velocity"}) {
    h5::Handle grp = h5::create_group(f, e);
    h5::write(grp, "value", g.data(), {frames, n, 3});
    h5::write(grp, "time", t);
  }
  for (const char* e : {"particles/intruder/position", "particles/intruder/velocity"}) {
    h5::Handle grp = h5::create_group(f, e);
    h5::write(grp, "value", in.data(), {frames, 3});
    h5::write(grp, "time", t);
  }
  h5::Handle run = h5::create_group(f, "run");
  h5::set_attr(run, "D", 2.0);
}

std::string slurp(const std::string& path) {
  std::ifstream is(path);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t c = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++c;
  return c;
}

// Every element closed in order (a stack of tag names): enough to call it well formed
// for this writer's output (no CDATA, no entities).
bool balanced(const std::string& xml, std::string* why) {
  std::vector<std::string> stack;
  for (std::size_t p = xml.find('<'); p != std::string::npos; p = xml.find('<', p + 1)) {
    const std::size_t q = xml.find('>', p);
    if (q == std::string::npos) return *why = "unterminated tag", false;
    const std::string tag = xml.substr(p + 1, q - p - 1);
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    const std::string name = tag.substr(tag[0] == '/' ? 1 : 0, tag.find_first_of(" \t\n/", 1) - (tag[0] == '/'));
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != name) return *why = "unexpected </" + name + ">", false;
      stack.pop_back();
    } else if (tag.back() != '/') {
      stack.push_back(name);
    }
  }
  if (!stack.empty()) return *why = "<" + stack.back() + "> not closed", false;
  return true;
}

TEST(Xdmf, DescribesEveryFrameByHyperslab) {
  TempDir tmp;
  const std::string run = tmp.file("run.h5");
  const hsize_t frames = 4, n = 7;
  write_snapshots(run, frames, n);
  EXPECT_EQ(write_xdmf(run), long(frames));
  const std::string path = xdmf_path(run);
  EXPECT_EQ(path, tmp.file("run.xdmf"));
  const std::string xml = slurp(path);
  std::string why;
  EXPECT_TRUE(balanced(xml, &why)) << why;
  EXPECT_NE(xml.find("<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">"), std::string::npos);
  // Two temporal collections, one grid per frame in each.
  EXPECT_EQ(count(xml, "<Grid "), 2 + 2 * frames);
  EXPECT_EQ(count(xml, "CollectionType=\"Temporal\""), 2u);
  EXPECT_EQ(count(xml, "<Time Value="), 2 * frames);
  EXPECT_EQ(count(xml, "TopologyType=\"Polyvertex\" NumberOfElements=\"7\""), frames);
  EXPECT_EQ(count(xml, "Name=\"velocity\""), 2 * frames);
  EXPECT_NE(xml.find("<Time Value=\"1.5\"/>"), std::string::npos);
  // Frame 3 of the grains: start 3 0 0, stride 1 1 1, count 1 7 3 of the (4, 7, 3) dataset.
  EXPECT_NE(xml.find(">3 0 0 1 1 1 1 7 3</DataItem>"), std::string::npos);
  EXPECT_NE(xml.find("Dimensions=\"4 7 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                     "run.h5:/particles/grains/position/value</DataItem>"),
            std::string::npos);
  EXPECT_NE(xml.find(">2 0 1 1 1 3</DataItem>"), std::string::npos);  // intruder, frame 2
  EXPECT_EQ(count(xml, "run.h5:/particles/grains/velocity/value"), frames);
  // Nothing of the data is copied: the description of 7 grains and of 7000 differ only
  // in the digits of N.
  {
    const std::string big = tmp.file("big.h5");
    write_snapshots(big, frames, 7000);
    write_xdmf(big);
    const std::string big_xml = slurp(xdmf_path(big));
    EXPECT_LT(big_xml.size(), xml.size() + 20 * 3 * frames);
    fs::remove(big), fs::remove(xdmf_path(big));
  }
  // Only the two files remain (no temporary file), and an existing one is refused on request.
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.dir), fs::directory_iterator()), 2);
  EXPECT_THROW(write_xdmf(run, Overwrite::Refuse), h5::IoError);
  EXPECT_EQ(write_xdmf(run, Overwrite::Allow), long(frames));
}

TEST(Xdmf, ARunWithoutSnapshotsIsAnError) {
  TempDir tmp;
  const std::string run = tmp.file("empty.h5");
  write_snapshots(run, 0, 5);
  EXPECT_THROW(write_xdmf(run), h5::IoError);
  EXPECT_FALSE(fs::exists(xdmf_path(run)));
  EXPECT_THROW(write_xdmf(tmp.file("missing.h5")), h5::IoError);
}

}  // namespace
}  // namespace gd
