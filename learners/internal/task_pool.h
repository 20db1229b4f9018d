// A tiny fixed pool of worker threads for independent tasks that may add further tasks
// (growing the subtrees of a decision tree in parallel). Results do not depend on the
// number of threads or on scheduling: each task writes only its own, preallocated output.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace autoexp::learners::internal {

/// Runs tasks on `threads` threads (1 = in the calling thread) until none is left.
class TaskPool {
 public:
  using Task = std::function<void(TaskPool&)>;

  explicit TaskPool(int threads) : threads_(threads < 1 ? 1 : threads) {}

  /// Queues a task (callable from inside tasks).
  void submit(Task task) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(std::move(task));
      ++pending_;
    }
    wake_.notify_one();
  }

  bool parallel() const { return threads_ > 1; }

  /// Runs all queued tasks (and those they add); rethrows the first exception of a task.
  void run() {
    std::vector<std::thread> workers;
    for (int i = 1; i < threads_; ++i) workers.emplace_back([this] { work(); });
    work();
    for (auto& w : workers) w.join();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void work() {
    while (true) {
      Task task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return !queue_.empty() || pending_ == 0; });
        if (queue_.empty()) return;       // pending_ == 0: all done
        task = std::move(queue_.back());  // newest first: depth first, cache friendly
        queue_.pop_back();
      }
      try {
        if (!failed_) task(*this);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!failed_.exchange(true)) error_ = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        --pending_;
      }
      wake_.notify_all();
    }
  }

  int threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Task> queue_;
  long pending_ = 0;
  std::atomic<bool> failed_{false};
  std::exception_ptr error_;
};

}  // namespace autoexp::learners::internal
