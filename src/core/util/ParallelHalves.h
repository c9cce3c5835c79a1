// The one way core splits work over a second thread (the machines it runs on have two cores
// or more; a pool would add start-up cost for no gain at two halves).
#pragma once

#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <utility>

namespace sharksim {

// Runs `beside` on a second thread while `here` runs on this one, and returns when both have
// finished. An exception from either is rethrown here after the join (here's first), so a
// failure can never leave a joinable thread to std::terminate the process (an out-of-memory in
// one half once did). When no thread can be started, both run here, one after the other.
template <typename Here, typename Beside>
void runConcurrently(Here&& here, Beside&& beside) {
  std::exception_ptr beside_error;
  std::thread worker;
  try {
    worker = std::thread([&] {
      try {
        beside();
      } catch (...) {
        beside_error = std::current_exception();
      }
    });
  } catch (const std::system_error&) {
    here();
    beside();
    return;
  }
  try {
    here();
  } catch (...) {
    worker.join();
    throw;
  }
  worker.join();
  if (beside_error) std::rethrow_exception(beside_error);
}

// body(begin, end) over [0, count): in two halves on two threads when count reaches
// `min_count_for_threads` and the machine has a second core, else in one call.
template <typename Body>
void forRangeInTwoHalves(std::size_t count, std::size_t min_count_for_threads, Body&& body) {
  if (count < min_count_for_threads || std::thread::hardware_concurrency() < 2) {
    body(std::size_t{0}, count);
    return;
  }
  const std::size_t half = count / 2;
  runConcurrently([&] { body(std::size_t{0}, half); }, [&] { body(half, count); });
}

}  // namespace sharksim
