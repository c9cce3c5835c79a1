// BigVector's storage: large blocks start on a 2 MiB boundary (so they can be huge pages), and a
// freed block serves the next allocation that fits (already resident: no page clear), up to a cap.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "core/util/BigVector.h"

namespace sharksim {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

bool onHugePageBoundary(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p) % (2 * kMiB) == 0;
}

TEST(BigVector, LargeStorageStartsOnAHugePageBoundary) {
  BigVector<char> big(9 * kMiB);
  EXPECT_TRUE(onHugePageBoundary(big.data()));
}

TEST(BigVector, AFreedBlockServesTheNextAllocationThatFits) {
  const void* first = nullptr;
  {
    BigVector<char> a(8 * kMiB);
    first = a.data();
  }
  EXPECT_GE(detail::cachedBigBytes(), 8 * kMiB);
  const BigVector<double> b(5 * kMiB / sizeof(double), 1.5);  // 6 MiB mapped: the 8 trimmed
  EXPECT_EQ(static_cast<const void*>(b.data()), first);
  EXPECT_TRUE(onHugePageBoundary(b.data()));
  // What the vector holds is its own, not the block's old bytes.
  EXPECT_EQ(std::accumulate(b.begin(), b.end(), 0.0), 1.5 * static_cast<double>(b.size()));
}

TEST(BigVector, TheCacheKeepsAtMost128MiB) {
  {
    BigVector<char> a(60 * kMiB), b(60 * kMiB), c(60 * kMiB);
    a[0] = b[0] = c[0] = 1;
  }
  EXPECT_LE(detail::cachedBigBytes(), 128 * kMiB);
  EXPECT_GE(detail::cachedBigBytes(), 120 * kMiB);  // two of the three are kept
}

TEST(BigVector, SmallStorageIsOrdinaryHeap) {
  const std::size_t before = detail::cachedBigBytes();
  { BigVector<int> small(1000, 7); }
  EXPECT_EQ(detail::cachedBigBytes(), before);
}

}  // namespace
}  // namespace sharksim
