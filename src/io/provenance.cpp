#include "io/provenance.hpp"

#include "kernels/hash_hex.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>

#include "build_info.hpp"
#include "io/h5.hpp"

namespace gd {

namespace {
std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}
}  // namespace

Provenance current_provenance(long threads, int argc, char** argv) {
  Provenance p;
  p.version = build::version;
  p.compiler = build::compiler;
  p.flags = build::flags;
  p.build_type = build::build_type;
  p.threads = threads;
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  p.host = host;
  p.started = now_utc();
  for (int i = 0; i < argc; ++i) {
    if (i) p.command_line += ' ';
    p.command_line += argv[i];
  }
  return p;
}

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw h5::IoError(path + ": cannot read");
  std::uint64_t h = 0xcbf29ce484222325ull;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 0x100000001b3ull;
    }
    if (!in) break;
  }
  return hash_hex(h);
}

void write_provenance(hid_t file, const Provenance& p) {
  h5::Handle g = h5::create_group(file, "provenance");
  h5::set_attr(g, "version", p.version);
  h5::set_attr(g, "compiler", p.compiler);
  h5::set_attr(g, "flags", p.flags);
  h5::set_attr(g, "build_type", p.build_type);
  h5::set_attr(g, "threads", std::int64_t(p.threads));
  h5::set_attr(g, "host", p.host);
  h5::set_attr(g, "started", p.started);
  h5::set_attr(g, "command_line", p.command_line);
  std::string inputs;
  for (const auto& [path, hash] : p.inputs) inputs += path + " " + hash + "\n";
  h5::set_attr(g, "inputs", inputs);
}

Provenance read_provenance(hid_t file) {
  h5::Handle g = h5::open_group(file, "provenance");
  Provenance p;
  p.version = h5::attr_string(g, "version");
  p.compiler = h5::attr_string(g, "compiler");
  p.flags = h5::attr_string(g, "flags");
  p.build_type = h5::attr_string(g, "build_type");
  p.threads = long(h5::attr_int(g, "threads"));
  p.host = h5::attr_string(g, "host");
  p.started = h5::attr_string(g, "started");
  p.command_line = h5::attr_string(g, "command_line");
  return p;
}

}  // namespace gd
