// Work off the GUI thread for dialogs. A TaskThread runs tasks one at a time, in order, on one
// thread of its own (for a device that is not thread-safe, such as a calibration capture): its
// owner's destructor drops the tasks not started and waits for the one running, so tasks must be
// short. A ResultMailbox hands a result to a QObject on that object's thread, or to nobody once
// the object has said it is going (its destructor calls Disconnect). RunDetached runs one long
// computation on a thread that nobody waits for but the process at exit, so that a dialog can
// close while it runs; the computation must hold copies of everything it reads.
// All of it is thread-safe.
#pragma once

#include <QObject>

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace ag {

class TaskThread {
 public:
  TaskThread();
  ~TaskThread();  // Stop()
  TaskThread(const TaskThread&) = delete;
  TaskThread& operator=(const TaskThread&) = delete;

  void Post(std::function<void()> task);
  // Drops the tasks not started, waits for the running one and ends the thread; later Posts are
  // dropped. A task that throws is dropped too (the thread goes on).
  void Stop();
  int Pending() const;  // queued and running

 private:
  void Run();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  bool running_task_ = false;
  bool stop_ = false;
  std::thread thread_;
};

class ResultMailbox {
 public:
  explicit ResultMailbox(QObject* receiver) : receiver_(receiver) {}
  // After this no delivery reaches the receiver (the receiver's destructor calls it first).
  void Disconnect();
  // Queues `deliver` to run on the receiver's thread; false (and nothing queued) once
  // disconnected. A delivery queued before the receiver is destroyed is dropped with it.
  bool Deliver(std::function<void()> deliver);

 private:
  std::mutex mutex_;
  QObject* receiver_;
};

// Starts `work` on its own thread; the process joins it at exit (and JoinDetachedJobs does).
void RunDetached(std::function<void()> work);
// Waits for every job started by RunDetached (tests; the process at exit).
void JoinDetachedJobs();

}  // namespace ag
