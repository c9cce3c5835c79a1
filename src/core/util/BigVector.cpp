#include "core/util/BigVector.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace sharksim::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t mappedSize(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

}  // namespace

void* allocateBig(std::size_t bytes) {
  if (bytes < kHugePage) {
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (!p) throw std::bad_alloc();
    return p;
  }
  // Map one huge page more than needed and trim, so the block starts on a 2 MiB boundary and
  // every one of its pages can be a huge page.
  const std::size_t size = mappedSize(bytes);
  void* raw =
      ::mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  // Pointer arithmetic on the mapping itself, not integers cast back to pointers.
  char* const start = static_cast<char*>(raw);
  const std::size_t misalign = reinterpret_cast<std::uintptr_t>(start) % kHugePage;
  const std::size_t lead = misalign == 0 ? 0 : kHugePage - misalign;
  char* const aligned = start + lead;
  if (lead > 0) ::munmap(start, lead);
  char* const end = start + size + kHugePage;
  if (end > aligned + size)
    ::munmap(aligned + size, static_cast<std::size_t>(end - (aligned + size)));
  void* p = aligned;
  ::madvise(p, size, MADV_HUGEPAGE);  // advice only: without THP this is ordinary memory
  return p;
}

void deallocateBig(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes < kHugePage) {
    std::free(p);
    return;
  }
  ::munmap(p, mappedSize(bytes));
}

}  // namespace sharksim::detail
