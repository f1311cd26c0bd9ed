// Test helpers: the fixed seed, a barrier for thread tests (never sleeps), Eigen matchers.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>

namespace ag::testing {

unsigned Seed();

// A whole file's bytes ("" when it cannot be read).
inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}
inline std::mt19937 MakeRng(unsigned salt = 0) { return std::mt19937(Seed() + salt); }

// A reusable barrier for n threads (std::barrier is C++20).
class Barrier {
 public:
  explicit Barrier(std::size_t n) : n_(n) {}
  void ArriveAndWait() {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::size_t generation = generation_;
    if (++count_ == n_) {
      count_ = 0;
      ++generation_;
      cv_.notify_all();
      return;
    }
    cv_.wait(lock, [&] { return generation_ != generation; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::size_t n_;
  std::size_t count_ = 0;
  std::size_t generation_ = 0;
};

template <typename A, typename B>
::testing::AssertionResult NearVec(const A& a, const B& b, double tol) {
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |a-b| = " << err << " > " << tol
                                       << "\n a = " << a.transpose() << "\n b = " << b.transpose();
}

}  // namespace ag::testing
