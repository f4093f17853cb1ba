// glint/core/parallel.h -- deterministic fork-join parallelism.
//
// Every parallel loop in glint splits its index range [0, n) into fixed contiguous chunks
// whose boundaries depend only on n and the chunk size, never on the thread count or on
// timing. Each chunk writes only its own outputs, so the result is bit-identical for any
// thread count. No floating-point reduction ever crosses chunks inside this helper: a caller
// that needs a sum keeps one partial per chunk and adds them in chunk order.
//
// Which thread runs which chunk never changes a result, but it decides where the chunk's data
// sits in the caches. So run() gives participant w of T the contiguous block of chunks
// [w n / T, (w + 1) n / T) first: two loops over the same number of chunks (a pass over the
// framebuffer's tiles, then the next pass over the same tiles) touch each chunk's memory from
// the same thread, so the data stays in that core's caches. On the 2-core VM glint is measured
// on, the two cores share no cache: a 5 MB buffer written on one core and read on the other
// took 0.84 ms, against 0.14 ms on one core. A participant that runs out of its own block
// steals from the far end of another's, so a slow block never stalls the loop.
//
// A ThreadPool is an explicit object passed down by the caller (no global pool). With
// threads == 1 everything runs on the calling thread.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "glint/core/function_ref.h"

namespace glint {

// A perturbed schedule, for tests: with max_delay_us > 0 every participant waits a
// pseudo-random 0 to max_delay_us microseconds before each chunk it takes (drawn from seed,
// the run and the participant), so that chunks finish in orders and on threads that an
// unloaded machine rarely shows. Results must not change.
struct SchedulePerturbation {
  uint64_t seed = 0;
  int max_delay_us = 0;
};

class ThreadPool {
 public:
  // threads: total workers including the caller; 0 means std::thread::hardware_concurrency().
  // A thread that cannot be started (a pids limit, RLIMIT_NPROC, no address space for its
  // stack) leaves the pool with the threads that did start, never a hang or a throw; size()
  // is then smaller and start_failure() says why.
  explicit ThreadPool(int threads = 1, SchedulePerturbation perturb = {});
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return size_; }
  // "" when every requested thread started, else "started K of N threads (why)".
  const std::string& start_failure() const { return start_failure_; }

  // Runs task(chunk) exactly once for every chunk in [0, chunks) and blocks until all are
  // done. The calling thread is participant 0 and worker i is participant i; each starts on
  // its own block (above) in increasing order. The order across blocks, and which thread runs
  // a stolen chunk, are unspecified and must not matter. Rethrows the exception of the
  // lowest-numbered chunk that threw, after all chunks finish. Not reentrant: a task must not
  // call run() on the same pool.
  void run(int64_t chunks, FunctionRef<void(int64_t chunk)> task);

 private:
  // One participant's block, packed as (end << 32) | next, claimed by compare-and-swap: the
  // owner takes `next` from the front, a thief takes `end - 1` from the back. On its own
  // cache line, so owners do not slow each other down.
  struct alignas(64) Block {
    std::atomic<uint64_t> range{0};
  };

  void participate(int self, uint64_t generation, FunctionRef<void(int64_t)> task);
  void execute(int64_t chunk, FunctionRef<void(int64_t)> task);
  // perturb_: the delay before a participant's next chunk; `state` is its generator.
  void perturbed_delay(uint64_t& state) const;
  void worker_loop(int self);

  int size_ = 1;
  std::string start_failure_;
  std::chrono::microseconds poll_{0};  // how much of an idle poll spins; the rest yields
  SchedulePerturbation perturb_;
  std::vector<std::thread> workers_;
  std::unique_ptr<Block[]> blocks_;                  // [size_]
  alignas(64) std::atomic<uint64_t> generation_{0};  // bumped when a run opens
  alignas(64) std::atomic<int64_t> finished_{0};     // chunks of the open run done
  std::atomic<int> active_{0};                       // workers inside the open run
  std::mutex mutex_;  // guards the fields below, joining a run, and the sleep of workers
  std::condition_variable wake_;
  FunctionRef<void(int64_t)> task_;  // the open run's task
  int64_t chunks_ = 0;
  bool open_ = false;  // a run is in progress and workers may join it
  bool stop_ = false;
  int64_t error_chunk_ = -1;
  std::exception_ptr error_;
};

// Calls body(begin, end) over [0, n) in chunks of `grain` elements (the last may be
// shorter). Chunk boundaries depend on n and grain only.
inline void parallel_for(ThreadPool& pool, int64_t n, int64_t grain,
                         FunctionRef<void(int64_t begin, int64_t end)> body) {
  if (n <= 0) return;
  if (grain < 1) grain = 1;
  const int64_t chunks = (n + grain - 1) / grain;
  pool.run(chunks, [&](int64_t c) {
    const int64_t begin = c * grain;
    body(begin, begin + grain < n ? begin + grain : n);
  });
}

}  // namespace glint
