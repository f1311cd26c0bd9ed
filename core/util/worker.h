// Worker: a thread with Start/Stop/Pause/Resume/Wait. Subclasses implement Run() and poll
// IsStopped() / call BlockIfPaused() in their loop. Run() is wrapped: an exception ends the thread,
// is logged and stored (Error()), and the error callback is invoked, so the owner can stop the
// motors and publish the message; it never terminates the process.
// Thread-safety: all public methods may be called from any thread except Run's own.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace ag {

class Worker {
 public:
  enum class State { kIdle, kRunning, kPaused, kFinished, kFailed };

  explicit Worker(std::string name);
  virtual ~Worker();  // stops and joins; subclasses should call Stop(); Wait(); in their destructor
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // Starts the thread. Throws CheckError if already started.
  void Start();
  // Asks Run() to finish (IsStopped() becomes true, a paused worker wakes up). Does not block.
  void Stop();
  void Pause();
  void Resume();
  // Blocks until Run() has returned (or returns at once if never started).
  void Wait();

  State GetState() const;
  bool IsRunning() const;
  // The message of the exception that ended Run(), if any.
  std::optional<std::string> Error() const;
  const std::string& Name() const { return name_; }
  // True while the worker's thread waits in BlockIfPaused (an event a caller can wait for: the
  // pause has taken effect). Thread-safe.
  bool HeldInPause() const;

  // Called on the worker's thread with the error message when Run() throws. Set before Start().
  void SetErrorCallback(std::function<void(const std::string&)> callback);

 protected:
  virtual void Run() = 0;
  bool IsStopped() const { return stop_.load(); }
  // Blocks while paused; returns at once when not paused or when stopped.
  void BlockIfPaused();

 private:
  void ThreadMain();

  const std::string name_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::condition_variable pause_cv_;
  bool paused_ = false;
  bool held_in_pause_ = false;
  bool started_ = false;
  State state_ = State::kIdle;
  std::optional<std::string> error_;
  std::function<void(const std::string&)> error_callback_;
};

}  // namespace ag
