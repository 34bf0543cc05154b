#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/h5.hpp"

namespace gd {

namespace fs = std::filesystem;
using h5::IoError;

namespace {
std::string folder_of(const std::string& path) {
  const fs::path p = fs::path(path).parent_path();
  return p.empty() ? "." : p.string();
}
}  // namespace

AtomicFile::AtomicFile(std::string path, Overwrite policy) : path_(std::move(path)) {
  const std::string dir = folder_of(path_);
  if (!fs::is_directory(dir)) throw IoError(path_ + ": folder '" + dir + "' does not exist");
  if (access(dir.c_str(), W_OK) != 0) throw IoError(path_ + ": folder '" + dir + "' is not writable");
  if (fs::exists(path_) && policy == Overwrite::Refuse)
    throw IoError(path_ + ": exists; pass --force to replace it");
  // access() says yes to root almost everywhere; only creating a file tells (/proc, /sys,
  // read-only mounts), and a run should know before hours of work, not at its first
  // checkpoint.
  const std::string probe = path_ + ".probe" + std::to_string(getpid());
  const int fd = ::open(probe.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
  if (fd < 0)
    throw IoError(path_ + ": cannot create files in folder '" + dir + "': " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
  temp_ = path_ + ".tmp" + std::to_string(getpid());
  remove_stale_temps();
}

// Temporary files of writers that were killed (their pid is gone) are removed.
void AtomicFile::remove_stale_temps() const {
  const fs::path p(path_);
  const std::string prefix = p.filename().string() + ".tmp";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder_of(path_), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const long id = std::stol(pid);
    if (id == long(getpid()) || (kill(pid_t(id), 0) != 0 && errno == ESRCH)) fs::remove(e.path(), ec);
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void sync_path(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY);
  if (fd < 0) throw IoError(path + ": cannot open to sync: " + std::strerror(errno));
  const int rc = fsync(fd);
  const int err = errno;
  close(fd);
  if (rc != 0) throw IoError(path + ": cannot sync to storage: " + std::strerror(err));
}

void AtomicFile::commit() {
  sync_path(temp_);
  if (std::rename(temp_.c_str(), path_.c_str()) != 0)
    throw IoError(path_ + ": cannot rename the new file into place: " + std::strerror(errno));
  committed_ = true;
  sync_path(folder_of(path_));
}

}  // namespace gd
