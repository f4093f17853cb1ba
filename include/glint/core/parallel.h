// glint/core/parallel.h -- deterministic fork-join parallelism.
//
// Every parallel loop in glint splits its index range [0, n) into fixed contiguous chunks
// whose boundaries depend only on n and the chunk size, never on the thread count or on
// timing. Each chunk writes only its own outputs, so the result is bit-identical for any
// thread count. No floating-point reduction ever crosses chunks inside this helper: a caller
// that needs a sum keeps one partial per chunk and adds them in chunk order.
//
// A ThreadPool is an explicit object passed down by the caller (no global pool). With
// threads == 1 everything runs on the calling thread.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace glint {

class ThreadPool {
 public:
  // threads: total workers including the caller; 0 means std::thread::hardware_concurrency().
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return size_; }

  // Runs task(chunk) for every chunk in [0, chunks). Chunks are claimed in increasing
  // order; which thread runs which chunk is unspecified and must not matter. Blocks until
  // all are done. Rethrows the first exception (lowest chunk index) after all finish.
  void run(int64_t chunks, const std::function<void(int64_t chunk)>& task);

 private:
  void worker_loop();

  int size_ = 1;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int64_t)>* task_ = nullptr;
  int64_t chunks_ = 0, next_ = 0, finished_ = 0;
  uint64_t generation_ = 0;
  bool stop_ = false;
  int64_t error_chunk_ = -1;
  std::exception_ptr error_;
};

// Calls body(begin, end) over [0, n) in chunks of `grain` elements (the last may be
// shorter). Chunk boundaries depend on n and grain only.
inline void parallel_for(ThreadPool& pool, int64_t n, int64_t grain,
                         const std::function<void(int64_t begin, int64_t end)>& body) {
  if (n <= 0) return;
  if (grain < 1) grain = 1;
  const int64_t chunks = (n + grain - 1) / grain;
  pool.run(chunks, [&](int64_t c) {
    const int64_t begin = c * grain;
    body(begin, begin + grain < n ? begin + grain : n);
  });
}

}  // namespace glint
