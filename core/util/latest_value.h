// LatestValue<T>: a mailbox holding the most recent value as std::shared_ptr<const T>, with a
// version counter. The engine publishes snapshots here; readers (the GUI's CoreBridge, tests) take
// the latest without ever blocking the writer for longer than a pointer swap. Thread-safe for any
// number of writers and readers. Published values are immutable.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>

namespace ag {

template <typename T>
class LatestValue {
 public:
  // Publishes a value; returns its version (1 for the first value).
  std::uint64_t Set(std::shared_ptr<const T> value) {
    std::uint64_t version;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      value_ = std::move(value);
      version = ++version_;
    }
    cv_.notify_all();
    return version;
  }
  std::uint64_t Set(T value) { return Set(std::make_shared<const T>(std::move(value))); }

  // The latest value, or nullptr before the first Set.
  std::shared_ptr<const T> Get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return value_;
  }

  // 0 before the first Set.
  std::uint64_t Version() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return version_;
  }

  // Waits until a value newer than `version` is published or the timeout passes; returns the
  // latest value and writes its version to *out_version (nullptr on timeout with no value).
  std::shared_ptr<const T> WaitNewer(std::uint64_t version, std::chrono::milliseconds timeout,
                                     std::uint64_t* out_version = nullptr) const {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return version_ > version; });
    if (out_version) *out_version = version_;
    return value_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::shared_ptr<const T> value_;
  std::uint64_t version_ = 0;
};

}  // namespace ag
