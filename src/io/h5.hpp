// src/io/h5.hpp: a thin RAII layer over the HDF5 C API: handles that close themselves,
// whole datasets written and read in one call, datasets that grow along their first
// axis, and scalar attributes. Every failure is an IoError naming the file and object;
// HDF5's own error printing is switched off.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gd::h5 {

struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An open HDF5 object (file, group, dataset, ...), closed when it goes out of scope.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  void reset();
  // Close now and report whether closing succeeded (a file's close writes its last
  // metadata: on a full disk it fails, and a caller must not commit the file).
  bool close_now();
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

Handle create_file(const std::string& path);  // fails if it exists
Handle open_file(const std::string& path, bool writable = false);
// Write everything of the file to storage (H5Fflush + fsync happen in the caller's rename).
void flush(hid_t file);
// Close a file whose objects are all closed, as its last write: IoError if it fails.
void close_file(Handle& file, const std::string& path);

// A group at `path` below loc, creating missing intermediate groups.
Handle create_group(hid_t loc, const std::string& path);
Handle open_group(hid_t loc, const std::string& path);
bool exists(hid_t loc, const std::string& path);

// Element types: double, std::int64_t, std::int32_t.
template <class T>
void write(hid_t loc, const std::string& name, const T* data, const std::vector<hsize_t>& dims,
           bool compress = true);
template <class T>
void write(hid_t loc, const std::string& name, const std::vector<T>& v, bool compress = true) {
  write(loc, name, v.data(), {hsize_t(v.size())}, compress);
}
void write_string(hid_t loc, const std::string& name, const std::string& text);

template <class T>
std::vector<T> read(hid_t loc, const std::string& name, std::vector<hsize_t>* dims = nullptr);
// Rows [first, first + count) along axis 0 (dims: the shape read, count x inner...).
template <class T>
std::vector<T> read_rows(hid_t loc, const std::string& name, hsize_t first, hsize_t count,
                         std::vector<hsize_t>* dims = nullptr);
std::string read_string(hid_t loc, const std::string& name);

// A chunked, compressed dataset of shape (0, inner...) that grows along axis 0.
template <class T>
void create_growing(hid_t loc, const std::string& name, const std::vector<hsize_t>& inner,
                    hsize_t chunk_rows);
// Appends `rows` rows (each the product of the inner dims in elements).
template <class T>
void append(hid_t loc, const std::string& name, const T* data, hsize_t rows);
// Overwrites a dataset that exists with data of its present shape.
template <class T>
void overwrite(hid_t loc, const std::string& name, const T* data);
// Shrinks a growing dataset to its first `rows` rows.
void truncate(hid_t loc, const std::string& name, hsize_t rows);
hsize_t rows(hid_t loc, const std::string& name);

void set_attr(hid_t loc, const std::string& name, const std::string& value);
void set_attr(hid_t loc, const std::string& name, double value);
void set_attr(hid_t loc, const std::string& name, std::int64_t value);
std::string attr_string(hid_t loc, const std::string& name);
double attr_double(hid_t loc, const std::string& name);
std::int64_t attr_int(hid_t loc, const std::string& name);
bool has_attr(hid_t loc, const std::string& name);

// The file a handle belongs to, for messages.
std::string file_name(hid_t loc);

}  // namespace gd::h5
