// kernels/aligned.hpp: 64-byte aligned storage for the structure-of-arrays particle store.
// One cache line per alignment unit keeps AVX-512 loads aligned at array starts and
// keeps one thread's writes off another thread's lines at the array boundaries.
#pragma once
#include <cstddef>
#include <new>
#include <vector>

namespace gd {

inline constexpr std::size_t kAlign = 64;

template <class T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() noexcept = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{kAlign}));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{kAlign}); }
  template <class U>
  bool operator==(const AlignedAllocator<U>&) const noexcept { return true; }
};

template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

using Doubles = AlignedVector<double>;

// Heap bytes a vector holds (its capacity), for memory accounting.
template <class V>
std::size_t heap_bytes(const V& v) {
  return v.capacity() * sizeof(typename V::value_type);
}
using Ints = AlignedVector<int>;

}  // namespace gd
