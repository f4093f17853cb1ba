#include "glint/core/parallel.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>

namespace glint {

namespace {

constexpr uint64_t pack(uint64_t next, uint64_t end) { return end << 32 | next; }
constexpr int64_t next_of(uint64_t range) { return int64_t(range & 0xffffffffu); }
constexpr int64_t end_of(uint64_t range) { return int64_t(range >> 32); }

// How long an idle thread polls before it sleeps. The runs of one frame come tens of
// microseconds apart, and waking a sleeping thread took about 30 us per run on the VM glint is
// measured on (ten runs a frame: 0.3 ms). Polling is bounded, so an idle pool costs nothing.
constexpr std::chrono::microseconds kPoll(100);
// With more threads than cores, a poll yields the core between checks (sched_yield) instead
// of spinning: that costs nothing when no other thread is runnable there and otherwise lets it
// run, quite possibly the worker whose chunk everyone waits for. With at most one thread a
// core a poll spins throughout: yielding there would hand the core to another process.

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Polls done() until it holds or `limit` has passed, spinning for the first `spin` of it and
// yielding the core after; returns done().
template <class Done>
bool poll_for(std::chrono::microseconds spin, std::chrono::microseconds limit, Done done) {
  const auto start = std::chrono::steady_clock::now();
  const auto spin_until = start + std::min(limit, spin);
  const auto deadline = start + limit;
  while (std::chrono::steady_clock::now() < spin_until) {
    for (int i = 0; i < 64; ++i) {
      if (done()) return true;
      cpu_relax();
    }
  }
  for (;;) {
    if (done()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::yield();
  }
}

// splitmix64: the perturbed schedule's generator.
uint64_t next_random(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

}  // namespace

ThreadPool::ThreadPool(int threads, SchedulePerturbation perturb) : perturb_(perturb) {
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  if (threads <= 0) threads = cores;
  size_ = threads;
  // More threads than cores: the waits yield the core from the start, where before they slept
  // at once and paid a wake-up per run (the 128^2 sphere: 0.23 ms a frame at 3 threads on 2
  // cores against 0.17 at 2). (Set before any worker starts, which reads it at once.)
  poll_ = threads <= cores ? kPoll : std::chrono::microseconds(0);
  blocks_.reset(new Block[size_]);
  for (int i = 1; i < threads; ++i) {
    try {
      workers_.emplace_back([this, i] { worker_loop(i); });
    } catch (const std::system_error& e) {
      // A thread that cannot start (a pids or process limit, the address space for its
      // stack): run with those that did. Every result is the same for any thread count, so
      // only speed is lost; the caller says so (start_failure). Throwing instead would leave
      // the started workers waiting on a condition variable that unwinding destroys.
      start_failure_ = "started " + std::to_string(i) + " of " + std::to_string(threads) +
                       " threads (" + e.code().message() + ")";
      size_ = i;
      break;
    }
  }
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::run(int64_t chunks, FunctionRef<void(int64_t)> task) {
  if (chunks <= 0) return;
  if (workers_.empty() || chunks == 1) {
    // As with workers: every chunk runs, then the lowest failing one's exception.
    std::exception_ptr first;
    for (int64_t c = 0; c < chunks; ++c) try {
        task(c);
      } catch (...) {
        if (!first) first = std::current_exception();
      }
    if (first) std::rethrow_exception(first);
    return;
  }
  if (chunks > int64_t(std::numeric_limits<uint32_t>::max()))
    throw std::length_error("glint::ThreadPool::run: more than 2^32 - 1 chunks");
  for (int w = 0; w < size_; ++w)
    blocks_[w].range.store(pack(uint64_t(chunks * w / size_), uint64_t(chunks * (w + 1) / size_)),
                           std::memory_order_relaxed);
  finished_.store(0, std::memory_order_relaxed);
  {
    std::lock_guard lock(mutex_);
    task_ = task;
    chunks_ = chunks;
    error_chunk_ = -1;
    error_ = nullptr;
    open_ = true;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  participate(0, generation_.load(std::memory_order_relaxed), task);

  // Every chunk was claimed before participate() returned; wait for the ones still running.
  const auto all_done = [&] { return finished_.load(std::memory_order_acquire) == chunks; };
  while (!poll_for(poll_, kPoll, all_done)) {
    const int64_t f = finished_.load(std::memory_order_acquire);
    if (f != chunks) finished_.wait(f, std::memory_order_acquire);
  }
  {
    std::lock_guard lock(mutex_);
    open_ = false;  // no worker joins from here on
  }
  // Workers that joined may still be looking for a chunk (there is none left); they must be
  // out before the blocks are reused by the next run.
  while (!poll_for(poll_, kPoll, [&] { return active_.load(std::memory_order_acquire) == 0; }))
    std::this_thread::yield();
  task_ = {};
  if (error_) std::rethrow_exception(error_);
}

void ThreadPool::execute(int64_t chunk, FunctionRef<void(int64_t)> task) {
  try {
    task(chunk);
  } catch (...) {
    std::lock_guard lock(mutex_);
    if (error_chunk_ < 0 || chunk < error_chunk_)
      error_chunk_ = chunk, error_ = std::current_exception();
  }
  if (finished_.fetch_add(1, std::memory_order_acq_rel) + 1 == chunks_) finished_.notify_all();
}

void ThreadPool::perturbed_delay(uint64_t& state) const {
  const uint64_t r = next_random(state);
  const auto delay = std::chrono::microseconds(int64_t(r % uint64_t(perturb_.max_delay_us + 1)));
  // One delay in eight gives the core up; the others spin (a sleep is at least the timer's
  // slack, too coarse to reorder chunks of a few microseconds).
  if ((r >> 40) % 8 == 0) {
    std::this_thread::sleep_for(delay);
    return;
  }
  const auto until = std::chrono::steady_clock::now() + delay;
  while (std::chrono::steady_clock::now() < until) cpu_relax();
}

void ThreadPool::participate(int self, uint64_t generation, FunctionRef<void(int64_t)> task) {
  const bool perturbed = perturb_.max_delay_us > 0;
  uint64_t state = perturb_.seed ^ (generation * 0x9e3779b97f4a7c15u) ^ uint64_t(self) << 56;
  // Own block first, front to back.
  std::atomic<uint64_t>& mine = blocks_[self].range;
  if (perturbed) perturbed_delay(state);
  uint64_t r = mine.load(std::memory_order_acquire);
  while (next_of(r) < end_of(r)) {
    if (mine.compare_exchange_weak(r, pack(uint64_t(next_of(r) + 1), uint64_t(end_of(r))),
                                   std::memory_order_acq_rel, std::memory_order_acquire)) {
      if (perturbed) perturbed_delay(state);
      execute(next_of(r), task);
      r = mine.load(std::memory_order_acquire);
    }
  }
  // Then the others', back to front, starting with the next participant's.
  for (int k = 1; k < size_; ++k) {
    std::atomic<uint64_t>& theirs = blocks_[(self + k) % size_].range;
    r = theirs.load(std::memory_order_acquire);
    while (next_of(r) < end_of(r)) {
      if (theirs.compare_exchange_weak(r, pack(uint64_t(next_of(r)), uint64_t(end_of(r) - 1)),
                                       std::memory_order_acq_rel, std::memory_order_acquire)) {
        if (perturbed) perturbed_delay(state);
        execute(end_of(r) - 1, task);
        r = theirs.load(std::memory_order_acquire);
      }
    }
  }
}

void ThreadPool::worker_loop(int self) {
  uint64_t seen = 0;
  for (;;) {
    const auto news = [&] { return generation_.load(std::memory_order_acquire) != seen; };
    std::unique_lock lock(mutex_, std::defer_lock);
    if (!poll_for(poll_, kPoll, news)) {
      lock.lock();
      wake_.wait(lock, news);
    } else {
      lock.lock();
    }
    if (stop_) return;
    seen = generation_.load(std::memory_order_relaxed);
    if (!open_) continue;  // that run finished before this worker got here
    active_.fetch_add(1, std::memory_order_relaxed);
    const FunctionRef<void(int64_t)> task = task_;
    lock.unlock();
    participate(self, seen, task);
    active_.fetch_sub(1, std::memory_order_release);
  }
}

}  // namespace glint
