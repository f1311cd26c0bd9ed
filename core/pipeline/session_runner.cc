#include "core/pipeline/session_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/util/check.h"
#include "core/util/logging.h"

namespace ag {

using SteadyClock = std::chrono::steady_clock;

const char* SessionRunnerModeName(SessionRunner::Mode mode) {
  switch (mode) {
    case SessionRunner::Mode::kPaused:
      return "paused";
    case SessionRunner::Mode::kPlaying:
      return "playing";
    case SessionRunner::Mode::kEnded:
      return "ended";
    case SessionRunner::Mode::kFailed:
      return "failed";
  }
  return "?";
}

SessionRunner::SessionRunner(Session* session, double speed) : session_(session), speed_(speed) {
  THROW_CHECK_MSG(session_ != nullptr, "the runner needs a session");
  THROW_CHECK_MSG(std::isfinite(speed) && speed >= 0, "speed must be >= 0");
  thread_ = std::thread([this] { Loop(); });
}

SessionRunner::~SessionRunner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  // A frame in progress may be long (a replay's frame period, a search); closing does not wait
  // for it.
  session_->GetEngine().InterruptStepped();
  thread_.join();
  if (live_started_) session_->StopLive();
}

void SessionRunner::Play() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == Mode::kPaused) {
    mode_ = Mode::kPlaying;
    resync_ = true;
  }
  wake_.notify_all();
}

void SessionRunner::Pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == Mode::kPlaying) mode_ = Mode::kPaused;
  wake_.notify_all();
}

void SessionRunner::Step() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!session_->Stepped()) return;
  if (mode_ == Mode::kPlaying) mode_ = Mode::kPaused;
  if (mode_ == Mode::kPaused) ++steps_;
  wake_.notify_all();
}

void SessionRunner::SetSpeed(double factor) {
  THROW_CHECK_MSG(std::isfinite(factor) && factor >= 0, "speed must be >= 0");
  std::lock_guard<std::mutex> lock(mutex_);
  speed_ = factor;
  resync_ = true;
  wake_.notify_all();
}

SessionRunner::Mode SessionRunner::GetMode() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return mode_;
}

std::string SessionRunner::Error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

int SessionRunner::PendingSteps() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return steps_;
}

bool SessionRunner::IdleLocked() const {
  return !busy_ && ((mode_ == Mode::kPaused && steps_ == 0) || mode_ == Mode::kEnded ||
                    mode_ == Mode::kFailed);
}

bool SessionRunner::Idle() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return IdleLocked();
}

bool SessionRunner::WaitUntilIdle(double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  return idle_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                        [this] { return IdleLocked(); });
}

// One frame of a stepped session, with the lock released while the engine runs.
void SessionRunner::RunOneFrame(std::unique_lock<std::mutex>* lock) {
  busy_ = true;
  lock->unlock();
  bool more = false;
  std::string error;
  try {
    // Frames at their own times (a live recording's, irregular): on to just past the next one,
    // so that a step is one frame however long the gap before it.
    const std::optional<double> next = session_->NextFrameTime();
    more = session_->Advance(next ? std::max(*next - session_->NowSeconds(), 0.0) + 1e-6
                                  : 1.0 / session_->FrameRateHz());
  } catch (const std::exception& e) {
    error = e.what();
  }
  lock->lock();
  busy_ = false;
  if (!error.empty()) {
    AG_LOG(ERROR) << "run failed: " << error;
    error_ = error;
    mode_ = Mode::kFailed;
  } else if (!more) {
    AG_LOG(INFO) << session_->Describe() << ": the run has ended";
    mode_ = Mode::kEnded;
  }
}

void SessionRunner::Loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  SteadyClock::time_point wall_anchor;
  double sim_anchor = 0.0;
  while (!quit_) {
    if (mode_ == Mode::kEnded || mode_ == Mode::kFailed ||
        (mode_ == Mode::kPaused && steps_ == 0)) {
      if (live_started_ && mode_ == Mode::kPaused) {
        lock.unlock();
        session_->StopLive();
        lock.lock();
        live_started_ = false;
      }
      idle_.notify_all();
      wake_.wait(lock);
      continue;
    }
    if (!session_->Stepped()) {  // live: the engine's own workers run it
      if (!live_started_) {
        lock.unlock();
        std::string error;
        try {
          session_->StartLive();
        } catch (const std::exception& e) {
          error = e.what();
        }
        lock.lock();
        if (!error.empty()) {
          error_ = error;
          mode_ = Mode::kFailed;
          continue;
        }
        live_started_ = true;
      }
      wake_.wait_for(lock, std::chrono::milliseconds(50));
      continue;
    }
    if (mode_ == Mode::kPaused) {  // a single step
      --steps_;
      RunOneFrame(&lock);
      continue;
    }
    if (resync_) {
      wall_anchor = SteadyClock::now();
      sim_anchor = session_->NowSeconds();
      resync_ = false;
    }
    RunOneFrame(&lock);
    if (mode_ != Mode::kPlaying || speed_ <= 0) continue;
    const double ahead_s = (session_->NowSeconds() - sim_anchor) / speed_;
    const auto due = wall_anchor + std::chrono::duration_cast<SteadyClock::duration>(
                                       std::chrono::duration<double>(ahead_s));
    wake_.wait_until(lock, due, [this] { return quit_ || mode_ != Mode::kPlaying || resync_; });
  }
  idle_.notify_all();
}

}  // namespace ag
