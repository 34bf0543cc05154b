// src/io/atomic_file.hpp: files that appear whole or not at all. Writers fill a
// temporary file beside the target; commit() syncs it to storage and renames it over
// the target, so a crash at any moment leaves either the old file or the new one.
#pragma once
#include <string>

namespace gd {

enum class Overwrite { Refuse, Allow };

class AtomicFile {
 public:
  // Refuses (IoError) when `path` exists and overwriting is not allowed, or when its
  // folder does not exist.
  AtomicFile(std::string path, Overwrite policy);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // removes the temporary file unless committed

  const std::string& temp_path() const { return temp_; }
  const std::string& path() const { return path_; }
  void commit();  // fsync the temporary file, rename it over the target, fsync the folder

 private:
  void remove_stale_temps() const;
  std::string path_, temp_;
  bool committed_ = false;
};

// fsync a file or folder by path; throws IoError on failure.
void sync_path(const std::string& path);

}  // namespace gd
