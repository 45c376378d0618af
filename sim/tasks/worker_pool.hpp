// A fixed pool of threads that runs one function over the indexes 0..n-1 and waits for all of
// them: the vectorised tasks step their worlds on it. Each index runs exactly once per call, on
// whichever thread takes it; what an index computes must not depend on which (it does not: each
// world is its own). The first exception a call raises is rethrown to its caller.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace singletrack {

class WorkerPool {
 public:
  explicit WorkerPool(int threads);  // threads >= 1; the caller's own thread is one of them
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void run(std::size_t count, const std::function<void(std::size_t)>& job);
  int threads() const { return int(workers_.size()) + 1; }

 private:
  void work();
  void take_jobs();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t count_ = 0, next_ = 0, finished_ = 0;
  unsigned long long generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace singletrack
