// kernels/hash_hex.hpp: how 64-bit hashes are written and read (16 lowercase hex digits):
// the state hash (state_hash.hpp) and the input files' hashes of the provenance record.
// Header-only, so that the file layer can use it without the engine.
#pragma once
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace gd {

inline std::string hash_hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// The inverse of hash_hex; throws std::invalid_argument unless `hex` is all hex digits.
inline std::uint64_t parse_hash_hex(const std::string& hex) {
  std::uint64_t h = 0;
  const char* end = hex.data() + hex.size();
  const auto r = std::from_chars(hex.data(), end, h, 16);
  if (hex.empty() || r.ec != std::errc() || r.ptr != end)
    throw std::invalid_argument("state hash '" + hex + "' is not hexadecimal");
  return h;
}

}  // namespace gd
