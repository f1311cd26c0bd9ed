#include "widgets/background_job.h"

#include <QMetaObject>

#include <atomic>
#include <memory>
#include <vector>

#include "core/util/logging.h"

namespace ag {

TaskThread::TaskThread() : thread_([this] { Run(); }) {}

TaskThread::~TaskThread() { Stop(); }

void TaskThread::Post(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) return;
    tasks_.push_back(std::move(task));
  }
  wake_.notify_one();
}

void TaskThread::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    tasks_.clear();
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

int TaskThread::Pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(tasks_.size()) + (running_task_ ? 1 : 0);
}

void TaskThread::Run() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || !tasks_.empty(); });
      if (stop_) return;
      task = std::move(tasks_.front());
      tasks_.pop_front();
      running_task_ = true;
    }
    try {
      task();
    } catch (const std::exception& e) {
      AG_LOG(WARNING) << "background task failed: " << e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    running_task_ = false;
  }
}

void ResultMailbox::Disconnect() {
  std::lock_guard<std::mutex> lock(mutex_);
  receiver_ = nullptr;
}

bool ResultMailbox::Deliver(std::function<void()> deliver) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!receiver_) return false;
  // Posted while the receiver is alive (its destructor disconnects under this lock first); Qt
  // removes the posted call if the receiver is destroyed before it runs.
  QMetaObject::invokeMethod(receiver_, std::move(deliver), Qt::QueuedConnection);
  return true;
}

namespace {

// The detached jobs' threads: finished ones are joined when a new one starts, the rest when the
// process ends (a static's destructor, after main returns and the QApplication is gone: a job
// outliving its dialog delivers nothing, so it touches no Qt object).
class DetachedJobs {
 public:
  ~DetachedJobs() { JoinAll(); }
  void Start(std::function<void()> work) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = jobs_.begin(); it != jobs_.end();) {
      if (*it->done) {
        it->thread.join();
        it = jobs_.erase(it);
      } else {
        ++it;
      }
    }
    auto done = std::make_shared<std::atomic<bool>>(false);
    jobs_.push_back({std::thread([work = std::move(work), done] {
                       try {
                         work();
                       } catch (const std::exception& e) {
                         AG_LOG(WARNING) << "background job failed: " << e.what();
                       }
                       *done = true;
                     }),
                     done});
  }
  void JoinAll() {
    std::vector<Job> jobs;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      jobs.swap(jobs_);
    }
    for (auto& j : jobs) j.thread.join();
  }

 private:
  struct Job {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };
  std::mutex mutex_;
  std::vector<Job> jobs_;
};

DetachedJobs& Jobs() {
  static DetachedJobs jobs;
  return jobs;
}

}  // namespace

void RunDetached(std::function<void()> work) { Jobs().Start(std::move(work)); }

void JoinDetachedJobs() { Jobs().JoinAll(); }

}  // namespace ag
