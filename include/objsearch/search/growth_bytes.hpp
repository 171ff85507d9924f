#pragma once
// A search stops at its memory limit before a container's growth, not
// after it: a doubling vector holds the old buffer and the new one at
// once, the old one copied into half of the new.
#include <cstddef>
#include <vector>

namespace objsearch::detail {

/// What the next reallocation of `v` would add to the resident memory at
/// its peak (the copy: its capacity again) once it is near: within 1/8 of
/// the capacity of growing.
template <class T>
std::size_t vector_growth_bytes(const std::vector<T>& v) {
  return v.size() + v.capacity() / 8 >= v.capacity() ? v.capacity() * sizeof(T) : 0;
}

}  // namespace objsearch::detail
