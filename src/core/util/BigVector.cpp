#include "core/util/BigVector.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <vector>

namespace sharksim::detail {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t mappedSize(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

// Freed blocks, kept for the next allocation: the stages of a load free arrays that the next
// stage allocates again (at a million fixes 260 MB were mapped for a peak of 186 MB), and on
// these VMs a fresh page costs more than the work done in it: the kernel zeroes each one, 42 % of
// `sharksim-cli info`'s samples (docs/performance.md). A reused block is already resident. At
// most kMaxCachedBytes are kept, so a window that has closed a track holds little of it.
class BlockCache {
 public:
  static constexpr std::size_t kMaxCachedBytes = std::size_t{128} << 20;

  // The smallest cached block of at least `size` bytes, its tail beyond `size` unmapped; null
  // when none is.
  void* take(std::size_t size) {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::size_t best = blocks_.size();
    for (std::size_t k = 0; k < blocks_.size(); ++k) {
      if (blocks_[k].size >= size &&
          (best == blocks_.size() || blocks_[k].size < blocks_[best].size))
        best = k;
    }
    if (best == blocks_.size()) return nullptr;
    const Block block = blocks_[best];
    blocks_.erase(blocks_.begin() + static_cast<std::ptrdiff_t>(best));
    cached_ -= block.size;
    char* const start = static_cast<char*>(block.start);
    if (block.size > size) ::munmap(start + size, block.size - size);  // sizes are whole huge pages
    return start;
  }
  // False when the cache is full: the caller unmaps the block.
  bool give(void* start, std::size_t size) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (cached_ + size > kMaxCachedBytes) return false;
    blocks_.push_back({start, size});
    cached_ += size;
    return true;
  }
  std::size_t cachedBytes() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return cached_;
  }

 private:
  struct Block {
    void* start;
    std::size_t size;
  };
  std::mutex mutex_;
  std::vector<Block> blocks_;
  std::size_t cached_ = 0;
};

BlockCache& blockCache() {
  // Never destroyed: a static BigVector may free its block after every other static is gone.
  static BlockCache* const cache = new BlockCache;
  return *cache;
}

void* mapHugePageBlock(std::size_t size) {
  // Map one huge page more than needed and trim, so the block starts on a 2 MiB boundary and
  // every one of its pages can be a huge page.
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
  ::madvise(aligned, size, MADV_HUGEPAGE);  // advice only: without THP this is ordinary memory
  return aligned;
}

}  // namespace

void* allocateBig(std::size_t bytes) {
  if (bytes < kHugePage) {
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (!p) throw std::bad_alloc();
    return p;
  }
  const std::size_t size = mappedSize(bytes);
  if (void* reused = blockCache().take(size)) return reused;
  return mapHugePageBlock(size);
}

void deallocateBig(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  if (bytes < kHugePage) {
    std::free(p);
    return;
  }
  const std::size_t size = mappedSize(bytes);
  if (!blockCache().give(p, size)) ::munmap(p, size);
}

std::size_t cachedBigBytes() {
  return blockCache().cachedBytes();
}

}  // namespace sharksim::detail
