#include "io/h5.hpp"

#include <algorithm>
#include <cstring>
#include <type_traits>
#include <numeric>

namespace gd::h5 {

namespace {

// HDF5 prints its error stack on every failure by default; the messages here replace it.
struct QuietErrors {
  QuietErrors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const QuietErrors quiet_errors;

[[noreturn]] void fail(hid_t loc, const std::string& what) {
  const std::string f = loc >= 0 ? file_name(loc) : std::string();
  throw IoError((f.empty() ? std::string() : f + ": ") + what);
}

template <class T>
hid_t mem_type();
template <>
hid_t mem_type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t mem_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <>
hid_t mem_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <>
hid_t mem_type<std::uint64_t>() { return H5T_NATIVE_UINT64; }

template <class T>
hid_t file_type();
template <>
hid_t file_type<double>() { return H5T_IEEE_F64LE; }
template <>
hid_t file_type<std::int64_t>() { return H5T_STD_I64LE; }
template <>
hid_t file_type<std::int32_t>() { return H5T_STD_I32LE; }
template <>
hid_t file_type<std::uint64_t>() { return H5T_STD_U64LE; }

template <class T>
constexpr H5T_class_t type_class() {
  return std::is_floating_point_v<T> ? H5T_FLOAT : H5T_INTEGER;
}

hsize_t product(const std::vector<hsize_t>& d, std::size_t from = 0) {
  return std::accumulate(d.begin() + long(from), d.end(), hsize_t(1), std::multiplies<>());
}

// About 64 k elements a chunk: large enough to compress well, small enough to read a
// few rows without decompressing the whole file.
std::vector<hsize_t> chunk_for(const std::vector<hsize_t>& dims) {
  std::vector<hsize_t> c = dims;
  const hsize_t inner = std::max<hsize_t>(1, product(dims, 1));
  c[0] = std::clamp<hsize_t>((1u << 16) / inner, 1, std::max<hsize_t>(1, dims[0]));
  return c;
}

Handle dataset_props(const std::vector<hsize_t>& chunk, bool compress) {
  Handle p(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(p, int(chunk.size()), chunk.data());
  if (compress) {
    H5Pset_shuffle(p);
    H5Pset_deflate(p, 4);
  }
  return p;
}

Handle link_props() {
  Handle p(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(p, 1);
  return p;
}

Handle open_dataset(hid_t loc, const std::string& name) {
  hid_t d = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
  if (d < 0) fail(loc, "missing dataset '" + name + "'");
  return Handle(d, H5Dclose);
}

std::vector<hsize_t> shape(hid_t dset) {
  Handle space(H5Dget_space(dset), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> d(std::size_t(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  return d;
}

Handle string_type(std::size_t n) {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t, std::max<std::size_t>(n, 1));
  H5Tset_strpad(t, H5T_STR_NULLPAD);
  return t;
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = H5I_INVALID_HID;
}

bool Handle::close_now() {
  const bool ok = !(id_ >= 0 && close_) || close_(id_) >= 0;
  id_ = H5I_INVALID_HID;
  return ok;
}

std::string file_name(hid_t loc) {
  const ssize_t n = H5Fget_name(loc, nullptr, 0);
  if (n <= 0) return {};
  std::string s(std::size_t(n) + 1, '\0');
  H5Fget_name(loc, s.data(), s.size());
  s.resize(std::size_t(n));
  return s;
}

Handle create_file(const std::string& path) {
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw IoError(path + ": cannot create the file (it exists, or the folder is missing or not writable)");
  return Handle(f, H5Fclose);
}

Handle open_file(const std::string& path, bool writable) {
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw IoError(path + ": not a readable HDF5 file (missing, truncated or corrupt)");
  hid_t f = H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw IoError(path + ": cannot open the HDF5 file");
  return Handle(f, H5Fclose);
}

void flush(hid_t file) {
  if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) fail(file, "cannot write the file (disk full?)");
}

void close_file(Handle& file, const std::string& path) {
  if (!file.close_now()) throw IoError(path + ": cannot finish writing the file (disk full?)");
}

Handle create_group(hid_t loc, const std::string& path) {
  if (exists(loc, path)) return open_group(loc, path);
  Handle lcpl = link_props();
  hid_t g = H5Gcreate2(loc, path.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail(loc, "cannot create group '" + path + "'");
  return Handle(g, H5Gclose);
}

Handle open_group(hid_t loc, const std::string& path) {
  hid_t g = H5Gopen2(loc, path.c_str(), H5P_DEFAULT);
  if (g < 0) fail(loc, "missing group '" + path + "'");
  return Handle(g, H5Gclose);
}

bool exists(hid_t loc, const std::string& path) {
  // Check each level: H5Lexists fails on a path whose parent is missing.
  std::size_t pos = 0;
  while (true) {
    pos = path.find('/', pos + 1);
    const std::string part = path.substr(0, pos);
    if (!part.empty() && part != "/" && H5Lexists(loc, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

template <class T>
void write(hid_t loc, const std::string& name, const T* data, const std::vector<hsize_t>& dims,
           bool compress) {
  Handle space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose);
  const bool chunked = compress && product(dims) >= 1024;
  Handle dcpl = chunked ? dataset_props(chunk_for(dims), true)
                        : Handle(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  Handle lcpl = link_props();
  Handle d(H5Dcreate2(loc, name.c_str(), file_type<T>(), space, lcpl, dcpl, H5P_DEFAULT), H5Dclose);
  if (d < 0) fail(loc, "cannot create dataset '" + name + "'");
  if (product(dims) > 0 && H5Dwrite(d, mem_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(loc, "cannot write dataset '" + name + "' (disk full?)");
  if (!d.close_now()) fail(loc, "cannot write dataset '" + name + "' (disk full?)");
}

void write_string(hid_t loc, const std::string& name, const std::string& text) {
  Handle t = string_type(text.size());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle lcpl = link_props();
  Handle d(H5Dcreate2(loc, name.c_str(), t, space, lcpl, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (d < 0) fail(loc, "cannot create dataset '" + name + "'");
  if (H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str()) < 0)
    fail(loc, "cannot write dataset '" + name + "'");
}

template <class T>
std::vector<T> read(hid_t loc, const std::string& name, std::vector<hsize_t>* dims) {
  Handle d = open_dataset(loc, name);
  Handle t(H5Dget_type(d), H5Tclose);
  if (H5Tget_class(t) != type_class<T>())
    fail(loc, "dataset '" + name + "' has the wrong type (expected " +
                  (type_class<T>() == H5T_FLOAT ? "floating point" : "integer") + ")");
  const std::vector<hsize_t> s = shape(d);
  std::vector<T> v(std::size_t(product(s)));
  if (!v.empty() && H5Dread(d, mem_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(loc, "cannot read dataset '" + name + "' (corrupt file?)");
  if (dims) *dims = s;
  return v;
}

template <class T>
std::vector<T> read_rows(hid_t loc, const std::string& name, hsize_t first, hsize_t count,
                         std::vector<hsize_t>* dims) {
  Handle d = open_dataset(loc, name);
  Handle t(H5Dget_type(d), H5Tclose);
  if (H5Tget_class(t) != type_class<T>())
    fail(loc, "dataset '" + name + "' has the wrong type (expected " +
                  (type_class<T>() == H5T_FLOAT ? "floating point" : "integer") + ")");
  std::vector<hsize_t> s = shape(d);
  if (s.empty() || first + count > s[0])
    fail(loc, "dataset '" + name + "' has no rows " + std::to_string(first) + ".." +
                  std::to_string(first + count) + " (it has " + std::to_string(s.empty() ? 0 : s[0]) + ")");
  s[0] = count;
  std::vector<T> v(std::size_t(product(s)));
  if (!v.empty()) {
    Handle file_space(H5Dget_space(d), H5Sclose);
    std::vector<hsize_t> start(s.size(), 0);
    start[0] = first;
    Handle mem_space(H5Screate_simple(int(s.size()), s.data(), nullptr), H5Sclose);
    if (H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, s.data(), nullptr) < 0 ||
        H5Dread(d, mem_type<T>(), mem_space, file_space, H5P_DEFAULT, v.data()) < 0)
      fail(loc, "cannot read rows of dataset '" + name + "' (corrupt file?)");
  }
  if (dims) *dims = s;
  return v;
}

std::string read_string(hid_t loc, const std::string& name) {
  Handle d = open_dataset(loc, name);
  Handle t(H5Dget_type(d), H5Tclose);
  if (H5Tget_class(t) != H5T_STRING || H5Tis_variable_str(t) > 0)
    fail(loc, "dataset '" + name + "' is not a fixed-length string");
  std::string s(H5Tget_size(t), '\0');
  if (H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()) < 0)
    fail(loc, "cannot read dataset '" + name + "'");
  s.resize(std::strlen(s.c_str()));
  return s;
}

template <class T>
void create_growing(hid_t loc, const std::string& name, const std::vector<hsize_t>& inner,
                    hsize_t chunk_rows) {
  std::vector<hsize_t> dims{0}, maxd{H5S_UNLIMITED}, chunk{std::max<hsize_t>(chunk_rows, 1)};
  for (hsize_t n : inner) dims.push_back(n), maxd.push_back(n), chunk.push_back(n);
  Handle space(H5Screate_simple(int(dims.size()), dims.data(), maxd.data()), H5Sclose);
  Handle dcpl = dataset_props(chunk, true);
  Handle lcpl = link_props();
  Handle d(H5Dcreate2(loc, name.c_str(), file_type<T>(), space, lcpl, dcpl, H5P_DEFAULT), H5Dclose);
  if (d < 0) fail(loc, "cannot create dataset '" + name + "'");
}

template <class T>
void append(hid_t loc, const std::string& name, const T* data, hsize_t n) {
  if (n == 0) return;
  Handle d = open_dataset(loc, name);
  std::vector<hsize_t> s = shape(d);
  const hsize_t old = s[0];
  s[0] += n;
  if (H5Dset_extent(d, s.data()) < 0) fail(loc, "cannot extend dataset '" + name + "'");
  Handle fspace(H5Dget_space(d), H5Sclose);
  std::vector<hsize_t> start(s.size(), 0), count = s;
  start[0] = old;
  count[0] = n;
  H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Handle mspace(H5Screate_simple(int(count.size()), count.data(), nullptr), H5Sclose);
  if (H5Dwrite(d, mem_type<T>(), mspace, fspace, H5P_DEFAULT, data) < 0)
    fail(loc, "cannot write dataset '" + name + "' (disk full?)");
  // Closing writes the chunk cache: on a full disk that is where the write fails.
  fspace.reset();
  mspace.reset();
  if (!d.close_now()) fail(loc, "cannot write dataset '" + name + "' (disk full?)");
}

template <class T>
void overwrite(hid_t loc, const std::string& name, const T* data) {
  Handle d = open_dataset(loc, name);
  if (H5Dwrite(d, mem_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(loc, "cannot write dataset '" + name + "' (disk full?)");
  if (!d.close_now()) fail(loc, "cannot write dataset '" + name + "' (disk full?)");
}

void truncate(hid_t loc, const std::string& name, hsize_t n) {
  Handle d = open_dataset(loc, name);
  std::vector<hsize_t> s = shape(d);
  if (s.empty() || s[0] < n) fail(loc, "dataset '" + name + "' is shorter than expected");
  s[0] = n;
  if (H5Dset_extent(d, s.data()) < 0) fail(loc, "cannot shrink dataset '" + name + "'");
}

hsize_t rows(hid_t loc, const std::string& name) {
  Handle d = open_dataset(loc, name);
  const std::vector<hsize_t> s = shape(d);
  return s.empty() ? 1 : s[0];
}

namespace {
void write_attr(hid_t loc, const std::string& name, hid_t type, const void* value) {
  if (H5Aexists(loc, name.c_str()) > 0) H5Adelete(loc, name.c_str());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(loc, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (a < 0 || H5Awrite(a, type, value) < 0) fail(loc, "cannot write attribute '" + name + "'");
}

Handle open_attr(hid_t loc, const std::string& name, H5T_class_t want) {
  if (H5Aexists(loc, name.c_str()) <= 0) fail(loc, "missing attribute '" + name + "'");
  Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle t(H5Aget_type(a), H5Tclose);
  if (H5Tget_class(t) != want) fail(loc, "attribute '" + name + "' has the wrong type");
  return a;
}
}  // namespace

void set_attr(hid_t loc, const std::string& name, const std::string& value) {
  Handle t = string_type(value.size());
  write_attr(loc, name, t, value.c_str());
}
void set_attr(hid_t loc, const std::string& name, double value) {
  write_attr(loc, name, H5T_NATIVE_DOUBLE, &value);
}
void set_attr(hid_t loc, const std::string& name, std::int64_t value) {
  write_attr(loc, name, H5T_NATIVE_INT64, &value);
}

std::string attr_string(hid_t loc, const std::string& name) {
  Handle a = open_attr(loc, name, H5T_STRING);
  Handle t(H5Aget_type(a), H5Tclose);
  if (H5Tis_variable_str(t) > 0) {  // written by h5py, say
    char* s = nullptr;
    Handle mt(H5Tget_native_type(t, H5T_DIR_DEFAULT), H5Tclose);
    H5Aread(a, mt, &s);
    std::string out = s ? s : "";
    H5free_memory(s);
    return out;
  }
  std::string s(H5Tget_size(t), '\0');
  H5Aread(a, t, s.data());
  s.resize(std::strlen(s.c_str()));
  return s;
}
double attr_double(hid_t loc, const std::string& name) {
  Handle a = open_attr(loc, name, H5T_FLOAT);
  double v = 0;
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  return v;
}
std::int64_t attr_int(hid_t loc, const std::string& name) {
  Handle a = open_attr(loc, name, H5T_INTEGER);
  std::int64_t v = 0;
  H5Aread(a, H5T_NATIVE_INT64, &v);
  return v;
}
bool has_attr(hid_t loc, const std::string& name) { return H5Aexists(loc, name.c_str()) > 0; }

#define GD_H5_INSTANTIATE(T)                                                                    \
  template void write<T>(hid_t, const std::string&, const T*, const std::vector<hsize_t>&, bool); \
  template std::vector<T> read<T>(hid_t, const std::string&, std::vector<hsize_t>*);              \
  template std::vector<T> read_rows<T>(hid_t, const std::string&, hsize_t, hsize_t, std::vector<hsize_t>*); \
  template void create_growing<T>(hid_t, const std::string&, const std::vector<hsize_t>&, hsize_t); \
  template void append<T>(hid_t, const std::string&, const T*, hsize_t);                          \
  template void overwrite<T>(hid_t, const std::string&, const T*);
GD_H5_INSTANTIATE(double)
GD_H5_INSTANTIATE(std::int64_t)
GD_H5_INSTANTIATE(std::int32_t)
GD_H5_INSTANTIATE(std::uint64_t)
#undef GD_H5_INSTANTIATE

}  // namespace gd::h5
