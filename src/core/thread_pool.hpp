// A fixed set of worker threads running index-parallel loops.
//
// parallel_for hands out indices dynamically; callers make results independent of
// which thread ran an index (each index writes only its own outputs), which is what
// keeps images bit-identical for any thread count.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace softlight {

class ThreadPool {
 public:
  // threads <= 0 means one per hardware thread.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls fn(index, worker) for index in [0, count), worker in [0, size()). The calling
  // thread takes part. Returns when all calls are done; rethrows the first exception.
  void parallel_for(int count, const std::function<void(int, int)>& fn);

 private:
  void worker_loop(int worker);
  void run_indices(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int job_count_ = 0;
  std::atomic<int> next_{0};
  int active_ = 0;
  unsigned generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

// Rows per band of for_rows: enough to amortize handing out indices, few enough that
// a frame of a few hundred rows still spreads over every thread.
constexpr int kRowsPerBand = 8;

// Calls rows(y0, y1) for consecutive bands [y0, y1) of kRowsPerBand rows (the last
// may be shorter) covering [0, height), on `pool`'s threads, or in order on this one
// when `pool` is null. Bands are the unit of work, so a pass that writes only rows
// y0..y1 - 1 gives the same result for any thread count.
void for_rows(int height, ThreadPool* pool, const std::function<void(int, int)>& rows);

}  // namespace softlight
