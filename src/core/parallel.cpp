#include "glint/core/parallel.h"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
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
// How often the adaptive pool samples the machine's load: /proc/stat counts in ticks of 10 ms,
// and a window of 200 ms on two cores holds 40 of them, so a tick's rounding is 0.05 of a core.
constexpr std::chrono::milliseconds kSampleEvery(kSampleMs);
// With more threads than cores, a poll yields the core between checks (sched_yield) instead
// of spinning: that costs nothing when no other thread is runnable there and otherwise lets it
// run, quite possibly the worker whose chunk everyone waits for. With at most one thread a
// core a poll spins throughout: yielding there would hand the core to another process.

// Whether the caller (participant 0) is pinned too, to the first allowed CPU, while the
// workers are. Not: it would also pin every thread the caller starts meanwhile (they inherit
// its affinity), and a pool made meanwhile would take that one CPU for its allowed set.
constexpr bool kPinCaller = false;

// The calling thread's affinity set to `cpus` (CPU ids below CPU_SETSIZE); a failure is
// ignored: pinning is performance state only.
void set_own_affinity(const int* cpus, size_t count) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (size_t i = 0; i < count; ++i) CPU_SET(cpus[i], &set);
  (void)pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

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

// /proc/stat's first line, "cpu user nice system idle iowait irq softirq steal ...", in ticks
// of 1 / sysconf(_SC_CLK_TCK) s summed over the cores: idle + iowait + steal, the time no
// process ran on a core of this machine (steal: the hypervisor ran another machine), in ns.
// false when it cannot be read or parsed.
bool read_idle_ns(int fd, double& idle_ns) {
  char text[256];
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  if (n <= 0) return false;
  text[n] = 0;
  if (std::strncmp(text, "cpu ", 4) != 0) return false;
  const char* p = text + 4;
  uint64_t field[8];
  for (uint64_t& f : field) {
    char* end = nullptr;
    f = std::strtoull(p, &end, 10);
    if (end == p) return false;
    p = end;
  }
  static const double tick_ns = 1e9 / double(sysconf(_SC_CLK_TCK));
  idle_ns = double(field[3] + field[4] + field[7]) * tick_ns;
  return true;
}

// This process's CPU time, every thread's, in ns.
double process_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}

// splitmix64: the perturbed schedule's generator.
uint64_t next_random(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15u);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

}  // namespace

PoolTrace::Times PoolTrace::times() const {
  struct Span {
    int64_t open = -1, all_done = -1, first_leave = -1;
  };
  std::map<uint64_t, Span> spans;  // by run
  for (const std::vector<Event>& list : events)
    for (const Event& e : list) {
      Span& s = spans[e.run];
      if (e.kind == Kind::kOpen) s.open = e.t_ns;
      if (e.kind == Kind::kAllDone) s.all_done = e.t_ns;
      if (e.kind == Kind::kLeave && (s.first_leave < 0 || e.t_ns < s.first_leave))
        s.first_leave = e.t_ns;
    }
  Times t;
  for (const auto& [run, s] : spans) {
    if (s.open < 0 || s.all_done < 0) continue;  // not traced whole
    ++t.runs;
    t.wall_ns += double(s.all_done - s.open);
    // The caller leaves before it sees every chunk done, so a whole run has a leave before its
    // end; a worker that joins late leaves after it, never first.
    if (s.first_leave >= 0) t.tail_ns += double(s.all_done - std::max(s.first_leave, s.open));
  }
  return t;
}

void PoolTrace::clear() {
  for (std::vector<Event>& list : events) list.clear();
}

int adaptive_extra(int max_extra, int extra, const LoadWindow& w) {
  if (max_extra <= 0) return 0;
  if (!(w.participants > 0) || !(w.wall_ns > 0) || !(w.own_ns >= 0.05 * w.wall_ns) ||
      !std::isfinite(w.busy_ns) || !std::isfinite(w.own_ns))
    return extra;
  // A tick's rounding can make busy_ns a little less than own_ns: no others then.
  const double k = w.participants * std::max(w.busy_ns - w.own_ns, 0.0) / w.own_ns;
  if (k < 0.25) return 0;
  if (k < 0.5) return extra;
  return int(std::clamp<double>(std::lround(2.0 * k), 1, max_extra));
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
  if (adaptive_) {
    caller_.stat_fd = open("/proc/stat", O_RDONLY | O_CLOEXEC);
    double idle = 0;
    if (caller_.stat_fd < 0 || !read_idle_ns(caller_.stat_fd, idle)) {
      // No load to read: one participant a core throughout, as a fixed pool.
      if (caller_.stat_fd >= 0) close(caller_.stat_fd);
      caller_.stat_fd = -1;
      adaptive_ = false;
      if (!perturb_.resize) max_size_ = threads;
    }
  }
  if (adaptive_) {
    // The CPUs to pin to while standby workers run: this thread's allowed set, which the
    // workers inherit (parallel.h). None where it cannot be read or holds one CPU.
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    if (sched_getaffinity(0, sizeof allowed, &allowed) == 0) {
      for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
        if (CPU_ISSET(cpu, &allowed)) pin_cpus_.push_back(cpu);
      if (pin_cpus_.size() < 2) pin_cpus_.clear();
    }
  }
  for (int i = 1; i < max_size_; ++i) {
    try {
      // Workers from `threads` on are the standby ones (the count asked for: size_ may still
      // fall below it here, but only for workers that never start).
      workers_.emplace_back([this, i, standby = i >= threads] { worker_loop(i, standby); });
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
  if (max_size_ == size_) adaptive_ = false, pin_cpus_.clear();
  if (adaptive_) sample(std::chrono::steady_clock::now());  // the first window opens here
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
  if (caller_.stat_fd >= 0) close(caller_.stat_fd);
  // A pinned caller (kPinCaller) gets its allowed set back.
  if (caller_.pin_seen % 2 == 1 && !pin_cpus_.empty())
    set_own_affinity(pin_cpus_.data(), pin_cpus_.size());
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
    uint64_t state = perturb_.seed ^ uint64_t(caller_.use.runs) * 0x2545f4914f6cdd1du;
    set_target(1 + int(next_random(state) % uint64_t(max_size_)));
    return target_.load(std::memory_order_relaxed);
  }
  if (!adaptive_) return size_;
  if (caller_.forced_extra >= 0) {
    decide(std::clamp(caller_.forced_extra, 0, max_size_ - size_));
  } else {
    const auto now = std::chrono::steady_clock::now();
    if (now >= caller_.next_sample) sample(now);
  }
  return size_ + caller_.extra;
}

void ThreadPool::decide(int extra) {
  caller_.extra = extra;
  set_target(size_ + extra);
  // Pinned while standby workers run, and only then (parallel.h). Only the caller writes the
  // counter; participants read it as they join the next run, which opens after this.
  const uint32_t pins = pin_generation_.load(std::memory_order_relaxed);
  if (!pin_cpus_.empty() && (pins % 2 == 1) != (extra > 0))
    pin_generation_.store(pins + 1, std::memory_order_relaxed);
}

void ThreadPool::follow_pin(int self, uint32_t& seen) const {
  const uint32_t pins = pin_generation_.load(std::memory_order_relaxed);
  if (pins == seen) return;
  seen = pins;
  if (pins % 2 == 1)
    set_own_affinity(&pin_cpus_[size_t(self) % pin_cpus_.size()], 1);
  else
    set_own_affinity(pin_cpus_.data(), pin_cpus_.size());
}

void ThreadPool::sample(std::chrono::steady_clock::time_point now) {
  CallerState& c = caller_;
  c.next_sample = now + kSampleEvery;
  double idle = 0;
  if (!read_idle_ns(c.stat_fd, idle)) return;  // this window says nothing
  const double wall =
      double(std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count());
  const double own = process_cpu_ns();
  if (c.sampled) {
    LoadWindow w;
    w.wall_ns = wall - c.wall_ns;
    w.own_ns = own - c.own_ns;
    w.busy_ns = double(cores_) * w.wall_ns - (idle - c.idle_ns);
    const int64_t runs = c.use.runs - c.use_at_sample.runs;
    w.participants =
        runs > 0 ? double(c.use.participants - c.use_at_sample.participants) / double(runs) : 0;
    decide(adaptive_extra(max_size_ - size_, c.extra, w));
  }
  c.sampled = true;
  c.wall_ns = wall, c.own_ns = own, c.idle_ns = idle;
  c.use_at_sample = c.use;
}

void ThreadPool::run(int64_t chunks, FunctionRef<void(int64_t)> task) {
  if (chunks <= 0) return;
  const int n = chunks == 1 || workers_.empty() ? 1 : next_run_size();
  if (chunks > 1 && !workers_.empty()) ++caller_.use.runs, caller_.use.participants += n;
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
  // Stored only when it changes: a fixed pool's never does, so its workers' copy of the line
  // stays valid from run to run.
  if (poll_us_.load(std::memory_order_relaxed) != int(poll.count()))
    poll_us_.store(int(poll.count()), std::memory_order_relaxed);
  finished_.store(0, std::memory_order_relaxed);
  if (trace_)
    note(0, PoolTrace::Kind::kOpen, generation_.load(std::memory_order_relaxed) + 1, chunks);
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
  const uint64_t generation = generation_.load(std::memory_order_relaxed);
  if (kPinCaller) follow_pin(0, caller_.pin_seen);
  if (trace_) note(0, PoolTrace::Kind::kJoin, generation, 0);
  participate(0, n, generation, task);

  // Every chunk was claimed before participate() returned; wait for the ones still running.
  const auto all_done = [&] { return finished_.load(std::memory_order_acquire) == chunks; };
  while (!poll_for(poll, kPoll, all_done)) {
    const int64_t f = finished_.load(std::memory_order_acquire);
    if (f != chunks) finished_.wait(f, std::memory_order_acquire);
  }
  if (trace_) note(0, PoolTrace::Kind::kAllDone, generation, chunks);
  {
    std::lock_guard lock(mutex_);
    open_ = false;  // no worker joins from here on
  }
  // Workers that joined may still be looking for a chunk (there is none left); they must be
  // out before the blocks are reused by the next run.
  while (!poll_for(poll, kPoll, [&] { return active_.load(std::memory_order_acquire) == 0; }))
    std::this_thread::yield();
  if (trace_) note(0, PoolTrace::Kind::kClose, generation, chunks);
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

void ThreadPool::traced(int self, PoolTrace::Kind kind, uint64_t run, int64_t chunk,
                        FunctionRef<void(int64_t)> task) {
  note(self, kind, run, chunk);
  execute(chunk, task);
  note(self, PoolTrace::Kind::kChunkDone, run, chunk);
}

void ThreadPool::note(int self, PoolTrace::Kind kind, uint64_t run, int64_t chunk) const {
  const auto now = std::chrono::steady_clock::now().time_since_epoch();
  trace_->events[size_t(self)].push_back(
      {int64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count()), run, chunk, self,
       kind});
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
  // The probe: off, one test a chunk (set only between runs, so read once).
  const bool trace = trace_ != nullptr;
  uint64_t state = perturb_.seed ^ (generation * 0x9e3779b97f4a7c15u) ^ uint64_t(self) << 56;
  // Own block first, front to back.
  std::atomic<uint64_t>& mine = blocks_[self].range;
  if (perturbed) perturbed_delay(state);
  uint64_t r = mine.load(std::memory_order_acquire);
  while (next_of(r) < end_of(r)) {
    if (mine.compare_exchange_weak(r, pack(uint64_t(next_of(r) + 1), uint64_t(end_of(r))),
                                   std::memory_order_acq_rel, std::memory_order_acquire)) {
      if (perturbed) perturbed_delay(state);
      if (trace) [[unlikely]]
        traced(self, PoolTrace::Kind::kOwn, generation, next_of(r), task);
      else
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
        if (trace) [[unlikely]]
          traced(self, PoolTrace::Kind::kStolen, generation, end_of(r) - 1, task);
        else
          execute(end_of(r) - 1, task);
        r = theirs.load(std::memory_order_acquire);
      }
    }
  }
  // No chunk is left to take: the run's tail starts, if no participant got here before.
  if (trace) note(self, PoolTrace::Kind::kLeave, generation, 0);
}

void ThreadPool::worker_loop(int self, bool standby) {
  uint64_t seen = 0;
  uint32_t pin_seen = 0;  // the pin state this worker follows (follow_pin)
  for (;;) {
    // Only a standby worker ever sleeps on standby_wake_ (a fixed pool's workers never read
    // target_); the others of a run that uses fewer (the perturbed schedule's) skip it below.
    if (standby && self >= target_.load(std::memory_order_acquire)) {
      // Standby: asleep until a run wants this worker (or the pool stops), its allowed set
      // back first if the standby workers just left.
      follow_pin(self, pin_seen);
      std::unique_lock lock(mutex_);
      standby_wake_.wait(lock,
                         [&] { return stop_ || self < target_.load(std::memory_order_relaxed); });
      if (stop_) return;
    }
    const auto news = [&] { return generation_.load(std::memory_order_acquire) != seen; };
    std::unique_lock lock(mutex_, std::defer_lock);
    const std::chrono::microseconds spin(poll_us_.load(std::memory_order_relaxed));
    bool slept = false;
    if (!poll_for(spin, kPoll, news)) {
      lock.lock();
      slept = !news();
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
    follow_pin(self, pin_seen);
    if (trace_) note(self, PoolTrace::Kind::kJoin, seen, slept ? 1 : 0);
    participate(self, n, seen, task);
    active_.fetch_sub(1, std::memory_order_release);
  }
}

}  // namespace glint
