#include "core/batch/BatchRunner.h"

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <thread>

namespace sharksim {
namespace {

// A queue of tasks that may add tasks: the pool stops when the queue is empty and no task is
// running (a file's load adds its individuals).
class TaskPool {
 public:
  using Task = std::function<void()>;

  void add(Task task) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      // Individuals first: they free their file's memory, and finish what is started.
      tasks_.push_front(std::move(task));
    }
    ready_.notify_one();
  }
  void addLast(Task task) {
    const std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back(std::move(task));
  }

  void run(unsigned threads) {
    std::vector<std::thread> pool;
    for (unsigned k = 0; k < threads; ++k) pool.emplace_back([this] { work(); });
    for (auto& t : pool) t.join();
  }

 private:
  void work() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      ready_.wait(lock, [this] { return !tasks_.empty() || running_ == 0; });
      if (tasks_.empty()) break;  // nothing queued and nothing running: done
      Task task = std::move(tasks_.front());
      tasks_.pop_front();
      ++running_;
      lock.unlock();
      task();
      lock.lock();
      --running_;
      if (running_ == 0 && tasks_.empty()) ready_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Task> tasks_;
  unsigned running_ = 0;
};

}  // namespace

std::vector<IndividualSummary> runBatch(const std::vector<std::string>& inputs,
                                        const BatchOptions& options, unsigned threads,
                                        const BatchProgressCallback& progress) {
  return runBatch(inputs, outputBases(inputs), options, threads, progress);
}

std::vector<IndividualSummary> runBatch(const std::vector<std::string>& inputs,
                                        const std::vector<std::string>& bases,
                                        const BatchOptions& options, unsigned threads,
                                        const BatchProgressCallback& progress) {
  if (bases.size() != inputs.size()) throw std::invalid_argument("runBatch: a base per input");
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  // Per input: its rows, filled by its individuals' tasks (each its own slot, no lock needed).
  std::vector<std::vector<IndividualSummary>> rows(inputs.size());
  std::mutex progress_mutex;
  BatchProgress counts;
  counts.files_total = inputs.size();
  auto report = [&](auto&& change) {
    const std::lock_guard<std::mutex> lock(progress_mutex);
    change(counts);
    if (progress) progress(counts);
  };
  TaskPool pool;
  for (std::size_t f = 0; f < inputs.size(); ++f) {
    pool.addLast([&, f] {
      auto file = std::make_shared<TrackFile>();
      try {
        *file = loadTrackFile(inputs[f], options.analysis);
        if (file->individuals.empty()) throw std::invalid_argument(inputs[f] + ": no fixes");
      } catch (const std::bad_alloc&) {
        rows[f] = {failedFileSummary(inputs[f], "not enough memory to read this file")};
        report([](BatchProgress& c) { ++c.files_done, ++c.files_failed; });
        return;
      } catch (const std::exception& e) {
        rows[f] = {failedFileSummary(inputs[f], e.what())};
        report([](BatchProgress& c) { ++c.files_done, ++c.files_failed; });
        return;
      }
      const std::size_t n = file->individuals.size();
      auto names =
          std::make_shared<std::vector<std::string>>(individualOutputNames(bases[f], *file));
      rows[f].resize(n);
      auto left = std::make_shared<std::size_t>(n);
      for (std::size_t i = 0; i < n; ++i) {
        pool.add([&, f, i, file, left, names] {
          rows[f][i] = runBatchIndividual(*file, i, options, (*names)[i]);
          report([&](BatchProgress& c) {
            ++c.individuals_done;
            if (--*left == 0) ++c.files_done;
          });
        });
      }
    });
  }
  pool.run(threads);
  std::vector<IndividualSummary> out;
  for (auto& file_rows : rows) {
    for (auto& row : file_rows) out.push_back(std::move(row));
  }
  return out;
}

}  // namespace sharksim
