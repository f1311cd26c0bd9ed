// Drives a Session on a thread of its own for an interactive front end: Play runs a stepped
// session frame by frame paced to the wall clock (speed 1 = real time, 0 = as fast as the CPU
// allows), Pause holds it between frames, Step runs exactly one frame. A live session is started
// by Play and stopped by Pause. Thread-safe: every method may be called from any thread (the GUI);
// none blocks on the engine except the destructor and WaitUntilIdle.
#pragma once

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "core/pipeline/session.h"

namespace ag {

class SessionRunner {
 public:
  enum class Mode { kPaused, kPlaying, kEnded, kFailed };

  explicit SessionRunner(Session* session, double speed = 1.0);
  ~SessionRunner();  // ends the thread (and stops a live session)
  SessionRunner(const SessionRunner&) = delete;
  SessionRunner& operator=(const SessionRunner&) = delete;

  void Play();
  void Pause();
  void Step();                   // stepped sessions only; stays paused
  void SetSpeed(double factor);  // >= 0
  Mode GetMode() const;
  std::string Error() const;  // when kFailed
  int PendingSteps() const;
  // True when the runner is paused with no step pending and no frame in progress, or ended.
  bool Idle() const;
  // Blocks until Idle(); false on timeout.
  bool WaitUntilIdle(double timeout_s);

 private:
  void Loop();
  bool IdleLocked() const;
  void RunOneFrame(std::unique_lock<std::mutex>* lock);

  Session* session_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  Mode mode_ = Mode::kPaused;
  int steps_ = 0;
  double speed_ = 1.0;
  bool quit_ = false;
  bool busy_ = false;  // inside Advance (the lock released)
  bool live_started_ = false;
  bool resync_ = true;  // re-anchor the pacing (after a pause or a speed change)
  std::string error_;
  std::thread thread_;
};

const char* SessionRunnerModeName(SessionRunner::Mode mode);

}  // namespace ag
