// Hand-off queues between workers.
//  - OneSlotQueue<T>: capture -> vision. Holds at most one item; Push replaces (drops) the oldest
//  so
//    the consumer always gets the freshest frame (back-pressure without latency build-up).
//  - FifoQueue<T>: GUI -> engine commands. Unbounded, never drops, order preserved.
// Both are thread-safe for any number of producers and consumers. Close() wakes blocked consumers;
// after Close, Pop returns what is left and then std::nullopt.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

namespace ag {

template <typename T>
class OneSlotQueue {
 public:
  // Returns true if an unconsumed item was dropped to make room.
  bool Push(T item) {
    bool dropped = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (closed_) return false;
      dropped = slot_.has_value();
      if (dropped) ++dropped_count_;
      slot_ = std::move(item);
    }
    cv_.notify_one();
    return dropped;
  }

  // Blocks until an item is available or the queue is closed.
  std::optional<T> Pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return slot_.has_value() || closed_; });
    return TakeLocked();
  }

  std::optional<T> TryPop() {
    std::lock_guard<std::mutex> lock(mutex_);
    return TakeLocked();
  }

  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    cv_.notify_all();
  }

  // Total number of items dropped since construction.
  std::size_t DroppedCount() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_count_;
  }

 private:
  std::optional<T> TakeLocked() {
    std::optional<T> out = std::move(slot_);
    slot_.reset();
    return out;
  }

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<T> slot_;
  bool closed_ = false;
  std::size_t dropped_count_ = 0;
};

template <typename T>
class FifoQueue {
 public:
  // Returns false (and drops nothing already queued) if the queue is closed.
  bool Push(T item) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (closed_) return false;
      items_.push_back(std::move(item));
    }
    cv_.notify_one();
    return true;
  }

  std::optional<T> Pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return !items_.empty() || closed_; });
    return TakeLocked();
  }

  std::optional<T> TryPop() {
    std::lock_guard<std::mutex> lock(mutex_);
    return TakeLocked();
  }

  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    cv_.notify_all();
  }

  std::size_t Size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_.size();
  }

 private:
  std::optional<T> TakeLocked() {
    if (items_.empty()) return std::nullopt;
    T out = std::move(items_.front());
    items_.pop_front();
    return out;
  }

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<T> items_;
  bool closed_ = false;
};

}  // namespace ag
