#include "core/util/BackgroundRelease.h"

#include <algorithm>
#include <chrono>
#include <system_error>
#include <utility>

namespace sharksim {

BackgroundRelease::~BackgroundRelease() {
  wait();
}

void BackgroundRelease::release(std::shared_ptr<const void> data) {
  pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                [](const std::future<void>& f) {
                                  return f.wait_for(std::chrono::seconds(0)) ==
                                         std::future_status::ready;
                                }),
                 pending_.end());
  if (!data || data.use_count() > 1) return;
  // The lambda owns the only reference, so the worker frees it even if this returns first.
  auto free_it = [owned = std::move(data)]() mutable { owned.reset(); };
  try {
    pending_.push_back(std::async(std::launch::async, std::move(free_it)));
  } catch (const std::system_error&) {
    // No thread to be had: free_it, destroyed here, frees the data on this thread.
  }
}

void BackgroundRelease::wait() {
  for (std::future<void>& f : pending_) f.wait();
  pending_.clear();
}

}  // namespace sharksim
