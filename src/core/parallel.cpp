#include "glint/core/parallel.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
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
// How often the adaptive pool samples the workers' schedstat: long enough to span several of
// the scheduler's slices (3-4 ms here), short enough to follow a process that starts or stops.
constexpr std::chrono::milliseconds kSampleEvery(20);
// Too little runnable time in a window to judge: below it the decision stays as it was.
constexpr double kMinRunnableNs = 5e6;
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

// A thread's /proc/thread-self/schedstat: "on-cpu-ns runqueue-wait-ns timeslices". false when
// it cannot be read or parsed.
bool read_schedstat(int fd, uint64_t& run_ns, uint64_t& wait_ns) {
  char text[96];
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  if (n <= 0) return false;
  text[n] = 0;
  char* end = nullptr;
  run_ns = std::strtoull(text, &end, 10);
  if (end == text || *end != ' ') return false;
  const char* second = end + 1;
  wait_ns = std::strtoull(second, &end, 10);
  return end != second;
}

// splitmix64: the perturbed schedule's generator.
uint64_t next_random(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

}  // namespace

int adaptive_extra(int cores, int max_extra, int extra, int active, double run_ns, double wait_ns) {
  if (max_extra <= 0) return 0;
  const double runnable = run_ns + wait_ns;
  if (!(runnable >= kMinRunnableNs)) return extra;
  const double share = std::max(run_ns / runnable, 1e-3);
  const double others = double(cores) / share - double(active);
  if (others < 0.2) return 0;
  if (others < 0.4) return extra;
  return int(std::clamp<long>(std::lround(2.0 * others), 1, max_extra));
}

int AdaptiveSchedule::step(int cores, int size, int max_extra, int64_t now_ms, double run_ns,
                           double wait_ns) {
  if (extra == 0 || probing) {
    extra = adaptive_extra(cores, max_extra, extra, size, run_ns, wait_ns);
    probing = false;
    next_probe_ms = now_ms + kProbeEvery;
  } else if (now_ms >= next_probe_ms) {
    probing = true;
    return size;
  }
  return size + extra;
}

ThreadPool::ThreadPool(int threads, SchedulePerturbation perturb) : perturb_(perturb) {
  cores_ = int(std::max(1u, std::thread::hardware_concurrency()));
  // The default pool adapts (parallel.h); on one core there is no worker to measure.
  adaptive_ = threads <= 0 && cores_ > 1;
  if (threads <= 0) threads = cores_;
  size_ = threads;
  max_size_ = adaptive_ || perturb_.resize ? threads + kMaxStandby : threads;
  target_.store(perturb_.resize ? max_size_ : size_, std::memory_order_relaxed);
  // With more threads than cores the waits yield the core from the start, where before they
  // slept at once and paid a wake-up per run (the 128^2 sphere: 0.23 ms a frame at 3 threads
  // on 2 cores against 0.17 at 2). (Set before any worker starts, which reads it at once.)
  poll_us_.store(size_ <= cores_ ? int(kPoll.count()) : 0, std::memory_order_relaxed);
  blocks_.reset(new Block[max_size_]);
  stats_.reset(new SchedStat[max_size_]);
  const bool measure = adaptive_;
  for (int i = 1; i < max_size_; ++i) {
    try {
      workers_.emplace_back([this, i, measure] { worker_loop(i, measure); });
    } catch (const std::system_error& e) {
      // A thread that cannot start (a pids or process limit, the address space for its
      // stack): run with those that did. Every result is the same for any thread count, so
      // only speed is lost; the caller says so (start_failure). Throwing instead would leave
      // the started workers waiting on a condition variable that unwinding destroys.
      if (i < size_) {
        start_failure_ = "started " + std::to_string(i) + " of " + std::to_string(threads) +
                         " threads (" + e.code().message() + ")";
        size_ = i;
      }
      max_size_ = i;
      {
        std::lock_guard lock(mutex_);
        target_.store(std::min(target_.load(std::memory_order_relaxed), i),
                      std::memory_order_relaxed);
      }
      break;
    }
  }
  if (max_size_ == size_) adaptive_ = false;
  next_sample_ = std::chrono::steady_clock::now() + kSampleEvery;
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  standby_wake_.notify_all();
  for (auto& w : workers_) w.join();
  for (int i = 0; i < max_size_; ++i)
    if (const int fd = stats_[i].fd.load(std::memory_order_relaxed); fd >= 0) close(fd);
}

void ThreadPool::set_target(int n) {
  const int before = target_.load(std::memory_order_relaxed);
  if (n == before) return;
  {
    // Under the mutex, so that a standby worker between its check and its sleep cannot miss
    // the change.
    std::lock_guard lock(mutex_);
    target_.store(n, std::memory_order_relaxed);
  }
  if (n > before) standby_wake_.notify_all();
}

int ThreadPool::next_run_size() {
  if (perturb_.resize) {
    uint64_t state = perturb_.seed ^ uint64_t(use_.runs) * 0x2545f4914f6cdd1du;
    set_target(1 + int(next_random(state) % uint64_t(max_size_)));
    return target_.load(std::memory_order_relaxed);
  }
  if (!adaptive_) return size_;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_sample_) return target_.load(std::memory_order_relaxed);
  next_sample_ = now + kSampleEvery;
  // The workers' time on a core and runnable off one since the last sample, summed over the
  // workers that run at one participant a core.
  double run = 0, wait = 0;
  for (int w = 1; w < max_size_; ++w) {
    SchedStat& s = stats_[w];
    const int fd = s.fd.load(std::memory_order_acquire);
    uint64_t r = 0, q = 0;
    if (fd < 0 || !read_schedstat(fd, r, q)) continue;
    // Only the workers of a run at one participant a core count (below); the others' readings
    // are kept for the next window.
    if (w < size_ && s.read && r >= s.run_ns && q >= s.wait_ns) {
      run += double(r - s.run_ns);
      wait += double(q - s.wait_ns);
    }
    s.run_ns = r, s.wait_ns = q, s.read = true;
  }
  // Only a window run at one participant a core measures the others: there every idle worker
  // spins on its core, so its waits for a core are other processes' doing. With standby
  // workers in the runs the idle ones yield to each other and wait by design (a worker of
  // four on two cores waits most of the time though nothing else runs). So while they run,
  // the pool goes back to one a core for one window every AdaptiveSchedule::kProbeEvery ms
  // and decides there.
  const int64_t now_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count();
  set_target(schedule_.step(cores_, size_, max_size_ - size_, now_ms, run, wait));
  return target_.load(std::memory_order_relaxed);
}

void ThreadPool::run(int64_t chunks, FunctionRef<void(int64_t)> task) {
  if (chunks <= 0) return;
  const int n = chunks == 1 || workers_.empty() ? 1 : next_run_size();
  if (chunks > 1 && !workers_.empty()) ++use_.runs, use_.participants += n;
  if (n == 1) {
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
  for (int w = 0; w < n; ++w)
    blocks_[w].range.store(pack(uint64_t(chunks * w / n), uint64_t(chunks * (w + 1) / n)),
                           std::memory_order_relaxed);
  const auto poll = n <= cores_ ? kPoll : std::chrono::microseconds(0);
  poll_us_.store(int(poll.count()), std::memory_order_relaxed);
  finished_.store(0, std::memory_order_relaxed);
  {
    std::lock_guard lock(mutex_);
    task_ = task;
    chunks_ = chunks;
    run_size_ = n;
    error_chunk_ = -1;
    error_ = nullptr;
    open_ = true;
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  participate(0, n, generation_.load(std::memory_order_relaxed), task);

  // Every chunk was claimed before participate() returned; wait for the ones still running.
  const auto all_done = [&] { return finished_.load(std::memory_order_acquire) == chunks; };
  while (!poll_for(poll, kPoll, all_done)) {
    const int64_t f = finished_.load(std::memory_order_acquire);
    if (f != chunks) finished_.wait(f, std::memory_order_acquire);
  }
  {
    std::lock_guard lock(mutex_);
    open_ = false;  // no worker joins from here on
  }
  // Workers that joined may still be looking for a chunk (there is none left); they must be
  // out before the blocks are reused by the next run.
  while (!poll_for(poll, kPoll, [&] { return active_.load(std::memory_order_acquire) == 0; }))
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

void ThreadPool::participate(int self, int n, uint64_t generation,
                             FunctionRef<void(int64_t)> task) {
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
  for (int k = 1; k < n; ++k) {
    std::atomic<uint64_t>& theirs = blocks_[(self + k) % n].range;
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

void ThreadPool::worker_loop(int self, bool measure) {
  if (measure) {
    // The adaptive pool's sample reads this thread's scheduler accounts (next_run_size).
    const int fd = open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
    stats_[self].fd.store(fd, std::memory_order_release);
  }
  uint64_t seen = 0;
  for (;;) {
    if (self >= target_.load(std::memory_order_acquire)) {
      // Standby: asleep until a run wants this worker (or the pool stops).
      std::unique_lock lock(mutex_);
      standby_wake_.wait(lock,
                         [&] { return stop_ || self < target_.load(std::memory_order_relaxed); });
      if (stop_) return;
    }
    const auto news = [&] { return generation_.load(std::memory_order_acquire) != seen; };
    std::unique_lock lock(mutex_, std::defer_lock);
    const std::chrono::microseconds spin(poll_us_.load(std::memory_order_relaxed));
    if (!poll_for(spin, kPoll, news)) {
      lock.lock();
      wake_.wait(lock, news);
    } else {
      lock.lock();
    }
    if (stop_) return;
    seen = generation_.load(std::memory_order_relaxed);
    // That run finished before this worker got here, or it does not use this worker.
    if (!open_ || self >= run_size_) continue;
    active_.fetch_add(1, std::memory_order_relaxed);
    const FunctionRef<void(int64_t)> task = task_;
    const int n = run_size_;
    lock.unlock();
    participate(self, n, seen, task);
    active_.fetch_sub(1, std::memory_order_release);
  }
}

}  // namespace glint
