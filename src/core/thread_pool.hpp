// A small fixed-size thread pool for data-parallel loops. Workers block on a condition variable
// (no spin-waiting: on a shared 2-core machine a preempted spinner stalls its partner). Results
// must depend only on the index, never on which thread ran it, so that 1 and N threads agree.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace srp {

class ThreadPool {
 public:
  // threads == 0: one per hardware core. threads == 1: no workers; loops run on the caller.
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return int(workers_.size()) + 1; }  // the caller takes part too

  // Calls fn(begin, end, slot) over [0, count) in contiguous chunks of at most `grain` indices;
  // slot in [0, size()) identifies the executing participant (for per-thread scratch buffers).
  // Blocks until every chunk is done. The first exception thrown by fn is rethrown here.
  void parallel_for(size_t count, size_t grain, const std::function<void(size_t, size_t, int)>& fn);

  static int hardware_threads();

 private:
  void worker_loop(int slot);
  void run_chunks(int slot);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(size_t, size_t, int)>* job_ = nullptr;
  size_t count_ = 0, grain_ = 1, next_ = 0;
  int active_ = 0;
  unsigned generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
  std::mutex call_mutex_;  // one parallel_for at a time per pool
};

}  // namespace srp
