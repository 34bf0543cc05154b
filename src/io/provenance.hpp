// src/io/provenance.hpp: what every output file records about how it was made: the
// program's version, compiler and flags, the thread count, the host, the time, the
// command line, and the hashes of the input files.
#pragma once
#include <hdf5.h>

#include <string>
#include <vector>

namespace gd {

struct Provenance {
  std::string version, compiler, flags, build_type;
  long threads = 0;
  std::string host, started, command_line;
  std::vector<std::pair<std::string, std::string>> inputs;  // path, content hash
};

// The provenance of this process now; `argv` joined into the command line.
Provenance current_provenance(long threads, int argc = 0, char** argv = nullptr);
// Content hash (FNV-1a 64 of the bytes, hex) of a file.
std::string file_hash(const std::string& path);

void write_provenance(hid_t file, const Provenance& p);  // group /provenance
Provenance read_provenance(hid_t file);

}  // namespace gd
