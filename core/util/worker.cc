#include "core/util/worker.h"

#include <exception>

#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {

Worker::Worker(std::string name) : name_(std::move(name)) {}

Worker::~Worker() {
  Stop();
  Wait();
}

void Worker::Start() {
  std::lock_guard<std::mutex> lock(mutex_);
  THROW_CHECK_MSG(!started_, "worker '" << name_ << "' was already started");
  started_ = true;
  state_ = State::kRunning;
  thread_ = std::thread(&Worker::ThreadMain, this);
}

void Worker::Stop() {
  stop_.store(true);
  std::lock_guard<std::mutex> lock(mutex_);
  paused_ = false;
  pause_cv_.notify_all();
}

void Worker::Pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (state_ == State::kRunning) {
    paused_ = true;
    state_ = State::kPaused;
  }
}

void Worker::Resume() {
  std::lock_guard<std::mutex> lock(mutex_);
  paused_ = false;
  if (state_ == State::kPaused) state_ = State::kRunning;
  pause_cv_.notify_all();
}

void Worker::Wait() {
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

Worker::State Worker::GetState() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

bool Worker::IsRunning() const {
  const State state = GetState();
  return state == State::kRunning || state == State::kPaused;
}

std::optional<std::string> Worker::Error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void Worker::SetErrorCallback(std::function<void(const std::string&)> callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  error_callback_ = std::move(callback);
}

void Worker::BlockIfPaused() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (paused_ && !stop_.load()) held_in_pause_ = true;
  pause_cv_.wait(lock, [this] { return !paused_ || stop_.load(); });
  held_in_pause_ = false;
}

bool Worker::HeldInPause() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return held_in_pause_;
}

void Worker::ThreadMain() {
  std::optional<std::string> error;
  try {
    Run();
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "unknown exception";
  }
  std::function<void(const std::string&)> callback;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_ = error ? State::kFailed : State::kFinished;
    error_ = error;
    callback = error_callback_;
  }
  if (error) {
    AG_LOG(ERROR) << "worker '" << name_ << "' failed: " << *error;
    if (callback) callback(*error);
  }
}

}  // namespace ag
