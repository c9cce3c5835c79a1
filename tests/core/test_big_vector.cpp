// BigVector's storage: large blocks start on a 2 MiB boundary, so they can be huge pages.
#include <gtest/gtest.h>

#include <cstdint>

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

}  // namespace
}  // namespace sharksim
