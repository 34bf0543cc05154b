#include "kernels/particles.hpp"

namespace gd {

void Grains::resize(std::size_t n) {
  for (Doubles* a : {&x, &y, &z, &vx, &vy, &vz, &fx, &fy, &fz}) a->resize(n, 0.0);
  for (Doubles* a : {&wx, &wy, &wz, &tx, &ty, &tz}) a->resize(spin ? n : 0, 0.0);
  id.resize(n, 0);
}

void Grains::set_spin(bool on) {
  spin = on;
  resize(size());
}

std::size_t Grains::bytes() const {
  std::size_t b = heap_bytes(id);
  for (const Doubles* a : {&x, &y, &z, &vx, &vy, &vz, &fx, &fy, &fz, &wx, &wy, &wz, &tx, &ty, &tz})
    b += heap_bytes(*a);
  return b;
}

void Grains::permute(std::span<const int> order, Doubles& scratch, Ints& iscratch) {
  const std::size_t n = size();
  scratch.resize(n);
  iscratch.resize(n);
  for (Doubles* a : {&x, &y, &z, &vx, &vy, &vz, &fx, &fy, &fz, &wx, &wy, &wz, &tx, &ty, &tz}) {
    if (a->size() != n) continue;  // the spin arrays of a frictionless run
    Doubles& src = *a;
#pragma omp parallel for schedule(static)
    for (std::size_t s = 0; s < n; ++s) scratch[s] = src[order[s]];
    src.swap(scratch);
  }
#pragma omp parallel for schedule(static)
  for (std::size_t s = 0; s < n; ++s) iscratch[s] = id[order[s]];
  id.swap(iscratch);
}

}  // namespace gd
