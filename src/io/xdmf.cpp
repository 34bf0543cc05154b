#include "io/xdmf.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "io/h5.hpp"

namespace gd {

namespace fs = std::filesystem;

namespace {

std::vector<hsize_t> dims_of(hid_t f, const std::string& path, const std::string& name) {
  if (!h5::exists(f, name)) throw h5::IoError(path + ": no dataset /" + name);
  h5::Handle d(H5Dopen2(f, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (d < 0) throw h5::IoError(path + ": cannot open /" + name);
  h5::Handle s(H5Dget_space(d), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(s);
  if (rank < 0) throw h5::IoError(path + ": cannot read the shape of /" + name);
  std::vector<hsize_t> dims(std::size_t(rank), 0);
  H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  return dims;
}

// A hyperslab of one frame f of a dataset of shape (frames, inner...).
std::string slab(const std::string& file, const std::string& dataset, const std::vector<hsize_t>& dims,
                 hsize_t f, const std::string& indent) {
  const std::size_t r = dims.size();
  std::string start = std::to_string(f), stride = "1", count = "1", full = std::to_string(dims[0]);
  for (std::size_t i = 1; i < r; ++i) {
    start += " 0";
    stride += " 1";
    count += fmt::format(" {}", dims[i]);
    full += fmt::format(" {}", dims[i]);
  }
  const std::string& shape = count;  // the slab's own shape
  std::string o;
  o += fmt::format("{}<DataItem ItemType=\"HyperSlab\" Dimensions=\"{}\" Type=\"HyperSlab\">\n", indent, shape);
  o += fmt::format("{}  <DataItem Dimensions=\"3 {}\" NumberType=\"UInt\" Format=\"XML\">{} {} {}</DataItem>\n",
                   indent, r, start, stride, count);
  o += fmt::format("{}  <DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}:/{}</DataItem>\n",
                   indent, full, file, dataset);
  o += indent + "</DataItem>\n";
  return o;
}

std::string collection(const std::string& name, const std::string& file, const std::string& group,
                       const std::vector<hsize_t>& dims, const std::vector<double>& time,
                       const std::string& extra_attributes) {
  const hsize_t frames = dims[0];
  const hsize_t points = dims.size() == 3 ? dims[1] : 1;
  std::string o = fmt::format("    <Grid Name=\"{}\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", name);
  for (hsize_t f = 0; f < frames; ++f) {
    o += fmt::format("      <Grid Name=\"{} {}\" GridType=\"Uniform\">\n", name, f);
    o += fmt::format("        <Time Value=\"{:.17g}\"/>\n", time[f]);
    o += fmt::format("        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n",
                     points);
    o += "        <Geometry GeometryType=\"XYZ\">\n";
    o += slab(file, group + "/position/value", dims, f, "          ");
    o += "        </Geometry>\n";
    o += "        <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
    o += slab(file, group + "/velocity/value", dims, f, "          ");
    o += "        </Attribute>\n";
    o += extra_attributes;
    o += "      </Grid>\n";
  }
  return o + "    </Grid>\n";
}

}  // namespace

std::string xdmf_path(const std::string& run_h5) {
  fs::path p(run_h5);
  p.replace_extension(".xdmf");
  return p.string();
}

long write_xdmf(const std::string& run_h5, Overwrite policy) {
  h5::Handle f = h5::open_file(run_h5);
  const std::string gp = "particles/grains/position/value", gv = "particles/grains/velocity/value";
  const std::string ip = "particles/intruder/position/value", iv = "particles/intruder/velocity/value";
  const std::vector<hsize_t> g = dims_of(f, run_h5, gp), ig = dims_of(f, run_h5, ip);
  if (g.size() != 3 || g[2] != 3 || dims_of(f, run_h5, gv) != g)
    throw h5::IoError(run_h5 + ": /" + gp + " and /" + gv + " are not both (frames, N, 3)");
  if (ig.size() != 2 || ig[0] != g[0] || dims_of(f, run_h5, iv) != ig)
    throw h5::IoError(run_h5 + ": the intruder's snapshots do not match the grains'");
  if (g[0] == 0)
    throw h5::IoError(run_h5 + ": the run has no snapshots (output.snapshot_every = 0): nothing to describe");
  const std::vector<double> tg = h5::read<double>(f, "particles/grains/position/time");
  const std::vector<double> ti = h5::read<double>(f, "particles/intruder/position/time");
  if (tg.size() != g[0] || ti.size() != g[0]) throw h5::IoError(run_h5 + ": snapshot times do not match the frames");
  double diameter = 0;
  if (h5::exists(f, "run")) {
    h5::Handle run = h5::open_group(f, "run");
    if (h5::has_attr(run, "D")) diameter = h5::attr_double(run, "D");
  }
  const std::string file = fs::path(run_h5).filename().string();
  const std::string diam = fmt::format(
      "        <Attribute Name=\"diameter\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      "          <DataItem Dimensions=\"1\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">{:.17g}</DataItem>\n"
      "        </Attribute>\n",
      diameter);
  std::string xml = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  xml += "<!-- written by granudrag from " + file + "; data referenced by hyperslab, not copied -->\n";
  xml += "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n  <Domain>\n";
  xml += collection("grains", file, "particles/grains", g, tg, "");
  xml += collection("intruder", file, "particles/intruder", ig, ti, diam);
  xml += "  </Domain>\n</Xdmf>\n";
  f.reset();

  AtomicFile out(xdmf_path(run_h5), policy);
  {
    std::ofstream os(out.temp_path(), std::ios::binary);
    os << xml;
    os.flush();
    if (!os) throw h5::IoError(out.temp_path() + ": cannot write");
  }
  out.commit();
  return long(g[0]);
}

}  // namespace gd
