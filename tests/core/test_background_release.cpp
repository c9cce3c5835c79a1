// BackgroundRelease (issue 16: a ten-million-fix track's 1.5 GB took the window's thread 145 ms
// to free): the last reference is dropped off the calling thread, a shared one is left to its
// other holders, and nothing outlives the releaser.
#include "core/util/BackgroundRelease.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

namespace sharksim {
namespace {

// Records where and whether it was destroyed.
struct Watched {
  Watched(std::atomic<bool>* f, std::thread::id* on, std::chrono::milliseconds l = {})
      : freed(f), freed_on(on), linger(l) {}
  Watched(const Watched&) = delete;
  Watched& operator=(const Watched&) = delete;
  std::atomic<bool>* freed;
  std::thread::id* freed_on;
  std::chrono::milliseconds linger;
  ~Watched() {
    std::this_thread::sleep_for(linger);
    *freed_on = std::this_thread::get_id();
    freed->store(true);
  }
};

TEST(BackgroundRelease, TheLastReferenceIsFreedOnAnotherThread) {
  std::atomic<bool> freed{false};
  std::thread::id freed_on;
  BackgroundRelease release;
  release.release(std::make_shared<Watched>(&freed, &freed_on));
  release.wait();
  EXPECT_TRUE(freed.load());
  EXPECT_NE(freed_on, std::this_thread::get_id());
}

TEST(BackgroundRelease, DataStillHeldElsewhereIsLeftToItsHolder) {
  std::atomic<bool> freed{false};
  std::thread::id freed_on;
  BackgroundRelease release;
  auto kept = std::make_shared<Watched>(&freed, &freed_on);
  release.release(kept);
  release.wait();
  EXPECT_FALSE(freed.load());
  EXPECT_EQ(kept.use_count(), 1);
  kept.reset();
  EXPECT_TRUE(freed.load());
  EXPECT_EQ(freed_on, std::this_thread::get_id());
}

TEST(BackgroundRelease, ItsDestructorWaitsForWhatIsBeingFreed) {
  std::atomic<bool> freed{false};
  std::thread::id freed_on;
  {
    BackgroundRelease release;
    release.release(std::make_shared<Watched>(&freed, &freed_on, std::chrono::milliseconds(200)));
    EXPECT_FALSE(freed.load());  // still sleeping in its destructor
  }
  EXPECT_TRUE(freed.load());
}

}  // namespace
}  // namespace sharksim
