// EventQueue: mutex + two condition variables; the consumer swaps whole batches out.
#include "recorder/internal/event_queue.h"

#include <algorithm>

namespace autoexp::recorder::internal {

EventQueue::EventQueue(std::size_t capacity)
    : capacity_(std::max<std::size_t>(capacity, 2)),
      wake_threshold_(std::max<std::size_t>(capacity_ / 4, 1)) {
  // Touch the whole buffer now, so that no page fault lands on a plan thread's call.
  items_.resize(capacity_);
  items_.clear();
}

bool EventQueue::push(Event&& event, bool urgent) {
  bool wake = false;
  {
    std::unique_lock lock(mutex_);
    while (items_.size() >= capacity_ && !closed_) {
      ++producers_waiting_;
      wake = consumer_waiting_;
      if (wake) not_empty_.notify_one();
      not_full_.wait(lock);
      --producers_waiting_;
    }
    if (closed_) return false;
    items_.push_back(std::move(event));
    urgent_ = urgent_ || urgent;
    wake = consumer_waiting_ && (urgent || items_.size() == wake_threshold_);
  }
  if (wake) not_empty_.notify_one();
  return true;
}

bool EventQueue::pop_all(std::vector<Event>& out, std::chrono::milliseconds period) {
  // Give `out` the full capacity, touched, before taking the lock: a swap then never
  // leaves a producer with a buffer that allocates or faults.
  if (out.capacity() < capacity_) {
    out.resize(capacity_);
    out.clear();
  }
  std::unique_lock lock(mutex_);
  const auto ready = [this] {
    return closed_ || urgent_ || items_.size() >= wake_threshold_ || producers_waiting_ > 0;
  };
  if (!ready()) {
    consumer_waiting_ = true;
    not_empty_.wait_for(lock, period, ready);
    consumer_waiting_ = false;
  }
  if (items_.empty()) return !closed_;
  // Hand over the batch; both buffers keep their capacity.
  out.swap(items_);
  urgent_ = false;
  if (producers_waiting_ > 0) not_full_.notify_all();
  return true;
}

void EventQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  not_empty_.notify_all();
  not_full_.notify_all();
}

}  // namespace autoexp::recorder::internal
