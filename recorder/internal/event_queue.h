// A bounded, blocking multi-producer/single-consumer queue of events: producers block while
// it is full (nothing is ever dropped); the consumer takes everything queued at once.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <vector>

#include "recorder/internal/event.h"

namespace autoexp::recorder::internal {

class EventQueue {
 public:
  /// `capacity`: events held at most (>= 2). The consumer is woken early once a quarter of
  /// that is queued or an urgent event arrives; otherwise it polls at its own period.
  explicit EventQueue(std::size_t capacity);

  /// Appends `event`, blocking while the queue is full. `urgent` wakes the consumer now.
  /// Returns false (and drops nothing, but does not queue) once close() was called.
  bool push(Event&& event, bool urgent = false);

  /// Swaps everything queued into `out` (which must be empty), waiting up to `period` for
  /// enough events, an urgent one or close(). Returns false when closed and empty.
  bool pop_all(std::vector<Event>& out, std::chrono::milliseconds period);

  /// Stops accepting events; the consumer still receives what is queued.
  void close();

  std::size_t capacity() const { return capacity_; }

 private:
  const std::size_t capacity_;
  const std::size_t wake_threshold_;
  std::mutex mutex_;
  std::condition_variable not_empty_;
  std::condition_variable not_full_;
  std::vector<Event> items_;
  bool urgent_ = false;
  bool closed_ = false;
  bool consumer_waiting_ = false;
  int producers_waiting_ = 0;
};

}  // namespace autoexp::recorder::internal
