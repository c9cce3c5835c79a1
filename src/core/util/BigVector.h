// std::vector for arrays of a million fixes: storage of 2 MiB and more comes from transparent
// huge pages. On the virtual machines this project runs on, a first touch of fresh 4 KiB pages
// costs about 3 ms per MiB (a page fault each), which made page faults, not parsing, the
// largest cost of reading a large track; huge pages cut the faults 512-fold (docs/performance.md).
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace sharksim {

namespace detail {
void* allocateBig(std::size_t bytes);  // huge-page backed when large; throws std::bad_alloc
void deallocateBig(void* p, std::size_t bytes) noexcept;
}  // namespace detail

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(detail::allocateBig(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { detail::deallocateBig(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept {
    return false;
  }
};

template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace sharksim
