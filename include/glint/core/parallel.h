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
// How many participants a run uses is performance state, never output state. A pool made with
// threads > 0 always uses that many (a fixed pool: `--threads N`, which is how to turn the
// adaptation off). The default pool (threads == 0) adapts to a shared machine: a run uses one
// participant a core while the machine is idle, and up to kMaxStandby standby workers more
// while other processes keep cores busy. On a fair scheduler two threads beside one busy
// process on two cores get 4/3 of a core, so a frame that is parallel throughout takes 1.5x
// its idle time whatever the hand-out; with four threads they get 8/5 (1.25x). Idle, extra
// threads cost small frames 3-7 % (three busy threads time-share two cores), so they run only
// while a core is taken.
//
// The pool sees a taken core in the machine's accounts, not in its own threads' waits: every
// kSampleMs at most, at the start of a run, the caller reads /proc/stat's first line (the
// cores' idle, iowait and stolen time) and this process's CPU time (CLOCK_PROCESS_CPUTIME_ID).
// The cores' busy time less this process's is what other processes ran (adaptive_extra
// below). A thread's own runqueue wait (/proc/thread-self/schedstat, which share6's pool read)
// does not tell: it sums every wake-up's latency, and a pool that sleeps and wakes several
// times a frame at hundreds of frames a second read 4-13 ms of wait per 20 ms on an idle
// machine. /proc/stat counts in ticks (10 ms), so a window spans kSampleMs = 200 ms, where a
// tick's error is 0.05 of a core. Between samples a run costs one steady_clock read (vDSO);
// a fixed pool reads nothing and writes nothing that its workers read, so its runs cost what
// they did before the adaptation. Standby workers sleep on their own condition variable, so an
// idle machine's runs never wake them. Where /proc/stat cannot be read, or on one core, the
// default pool stays at one participant a core. Chunk boundaries never depend on any of this
// (above), so the output is the same bits whatever the pool decides, run by run.
//
// While its standby workers run (and only then: never on an idle machine, never in a fixed pool),
// the adaptive pool pins its workers, worker i to the (i mod count)-th CPU of the set the process
// was allowed when the pool was made (sched_getaffinity: a user's taskset is respected; with one
// CPU allowed, or where the calls fail, nothing is pinned). Why: beside a busy loop on one of two
// cores, session 20's trace of the torus gave the pool's four participants 1.38 cores, where a fair
// share of five runnable threads is 1.6; the scheduler gathers woken workers on the caller's core,
// beside the loop, rather than spreading them, and pinning spreads them by force. 30 quiet pairs
// with the workers pinned (4 standby) measured 1.31 of the idle frame against the default's 1.42,
// part of it a slower idle frame (docs/performance.md, goal 4). When the standby workers leave (the
// machine idle again) every pinned thread gets its whole allowed set back. A thread sets its own
// affinity (pthread_setaffinity_np), when it joins a run (or, a standby worker, before it sleeps)
// and only when the pool's pin state changed since its last look (a counter, odd while pinned, on
// the line workers read anyway): no system call per run otherwise. The caller is not pinned
// (kPinCaller in parallel.cpp says why), and the standby workers are still kMaxStandby (session
// 20's 1.31 was with four: docs/performance.md, session 21, for what was measured of both).
// Affinity is performance state too: no result depends on it.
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
// With resize, each run uses a pseudo-random number of participants from 1 to max_size()
// (drawn from seed and the run), as an adaptive pool that switches between and within frames
// would: standby workers are woken and sent back to sleep from one run to the next.
struct SchedulePerturbation {
  uint64_t seed = 0;
  int max_delay_us = 0;
  bool resize = false;
};

// The pool's one probe: off unless ThreadPool::set_trace is given one (then a chunk costs one
// null test, and nothing else), and then each participant appends to its own list only (no
// lock, no shared line), at steady_clock times in ns. Two tools read it: studies/perf/pool_trace
// (how a frame's runs are handed out, who waits where) and `glint bench --pool-timing` (times()
// below: the runs' wall time and tails). Tracing costs two clock reads a chunk and a few a run.
// A run of one chunk, or on a pool without workers, runs inline and is not traced.
struct PoolTrace {
  enum class Kind : uint8_t {
    kOpen,       // the caller opens run `run` (chunk: its chunk count)
    kJoin,       // a participant starts on the run (chunk: 1 if the worker slept before it)
    kOwn,        // it starts a chunk of its own block
    kStolen,     // it starts a chunk stolen from another's block
    kChunkDone,  // it finished that chunk
    kLeave,      // it found no chunk left
    kAllDone,    // the caller saw every chunk finished
    kClose,      // the caller saw every worker out of the run (run() returns)
  };
  struct Event {
    int64_t t_ns;
    uint64_t run;  // the pool's generation: one per traced run, increasing
    int64_t chunk;
    int32_t participant;
    Kind kind;
  };
  // [participant]: each participant's events in its order. Reserve before tracing: a push that
  // reallocates times the allocation, not the pool.
  std::vector<std::vector<Event>> events;

  // The traced runs (those with an opening and an end), their wall time, from the opening
  // (kOpen) to the caller seeing every chunk done (kAllDone), and their tails, from the moment
  // the first participant found no chunk left to take (the run's earliest kLeave) to that end;
  // ns, summed over the runs. A tail is where a run's participants wait for the chunks still
  // running; on a machine where another process takes a core, for a chunk whose thread that
  // process has descheduled (docs/performance.md, "A shared machine").
  struct Times {
    int64_t runs = 0;
    double wall_ns = 0;
    double tail_ns = 0;
  };
  Times times() const;
  // Every list emptied, its capacity kept (so that the next runs traced allocate nothing).
  void clear();
};

// The most standby workers a default (adaptive) pool keeps beside its one thread a core.
constexpr int kMaxStandby = 2;

// How often the adaptive pool samples the machine's load (parallel.h's opening comment).
constexpr int kSampleMs = 200;

// One window of the adaptive pool's samples: its wall time, this process's CPU time, the
// machine's busy time (every core's time less its idle, iowait and stolen time, summed over
// the cores), all in nanoseconds, and the mean participants of the window's pooled runs (0:
// none ran).
struct LoadWindow {
  double wall_ns = 0, own_ns = 0, busy_ns = 0, participants = 0;
};

// The adaptive pool's decision, a pure function of one window. Other processes ran
// busy_ns - own_ns. A fair scheduler gives each runnable thread an equal share, so beside
// `participants` threads of this process that ran own_ns, the others' time implies
// k = participants (busy_ns - own_ns) / own_ns other runnable threads. Returns the standby
// workers the next runs use, 0 to max_extra: 0 while k < 0.25, two a taken core (2 k
// rounded, at least 1) from k >= 0.5, and `extra` unchanged in between (hysteresis), when no
// pooled run was in the window, when this process ran less than a twentieth of it (too little
// seen to judge) or on figures that are not finite.
int adaptive_extra(int max_extra, int extra, const LoadWindow& w);

class ThreadPool {
 public:
  // threads: total workers including the caller, a fixed pool; 0 (the default of every
  // command) means one a core (std::thread::hardware_concurrency()) and kMaxStandby standby
  // workers, the adaptive pool above. A thread that cannot be started (a pids limit,
  // RLIMIT_NPROC, no address space for its stack) leaves the pool with the threads that did
  // start, never a hang or a throw; size() is then smaller and start_failure() says why (a
  // standby worker that cannot start only lowers max_size()).
  explicit ThreadPool(int threads = 1, SchedulePerturbation perturb = {});
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // The participants of a run on an idle machine (a fixed pool's always).
  int size() const { return size_; }
  // With the standby workers: the most participants a run may use.
  int max_size() const { return max_size_; }
  bool adaptive() const { return adaptive_; }
  // Runs so far of more than one chunk on a pool with workers, and their participants summed:
  // the mean is the thread count the runs used (a report, e.g. `glint bench`'s threads_mean).
  // The runs' times: PoolTrace (set_trace).
  struct Use {
    int64_t runs = 0;
    int64_t participants = 0;
  };
  Use use() const { return caller_.use; }
  // "" when every requested thread started, else "started K of N threads (why)".
  const std::string& start_failure() const { return start_failure_; }

  // Runs task(chunk) exactly once for every chunk in [0, chunks) and blocks until all are
  // done. The calling thread is participant 0 and worker i is participant i; each starts on
  // its own block (above) in increasing order. The order across blocks, and which thread runs
  // a stolen chunk, are unspecified and must not matter. Rethrows the exception of the
  // lowest-numbered chunk that threw, after all chunks finish. Not reentrant: a task must not
  // call run() on the same pool.
  void run(int64_t chunks, FunctionRef<void(int64_t chunk)> task);

  // The CPUs the adaptive pool pins its workers to while standby workers run (the process's
  // allowed set when the pool was made, in increasing order; participant i on the (i mod
  // size)-th); empty where it never pins (a fixed pool, one CPU allowed, the calls failed).
  const std::vector<int>& pin_cpus() const { return pin_cpus_; }

  // A test seam: from the next run on, the adaptive pool's decision is `extra` standby
  // workers (clamped to 0 .. max_size() - size()), as if its samples had made it, with the
  // pinning that goes with it; -1 gives the decision back to the samples. Only between runs;
  // a pool that does not adapt ignores it.
  void force_standby(int extra) { caller_.forced_extra = extra; }

  // Traces every later run into `trace` (nullptr: off, the default), which must outlive them and
  // hold max_size() lists; only between runs.
  void set_trace(PoolTrace* trace) { trace_ = trace; }

 private:
  // One participant's block, packed as (end << 32) | next, claimed by compare-and-swap: the
  // owner takes `next` from the front, a thief takes `end - 1` from the back. On its own
  // cache line, so owners do not slow each other down.
  struct alignas(64) Block {
    std::atomic<uint64_t> range{0};
  };

  // Participant `self` of a run of n: its own block, then the others'.
  void participate(int self, int n, uint64_t generation, FunctionRef<void(int64_t)> task);
  void execute(int64_t chunk, FunctionRef<void(int64_t)> task);
  // execute() between the probe's two events of the chunk (kind: kOwn or kStolen; trace_ set).
  void traced(int self, PoolTrace::Kind kind, uint64_t run, int64_t chunk,
              FunctionRef<void(int64_t)> task);
  // The probe's event (trace_ set).
  void note(int self, PoolTrace::Kind kind, uint64_t run, int64_t chunk) const;
  // perturb_: the delay before a participant's next chunk; `state` is its generator.
  void perturbed_delay(uint64_t& state) const;
  // standby: a worker beyond the threads asked for (the adaptive pool's, the resizing
  // schedule's), which sleeps while target_ leaves it out.
  void worker_loop(int self, bool standby);
  // The participants of the next run: the adaptive pool's sample (at most every kSampleMs)
  // or the perturbed schedule's draw; wakes standby workers it adds.
  int next_run_size();
  // The adaptive pool's sample: reads the machine's load and decides (next_run_size).
  void sample(std::chrono::steady_clock::time_point now);
  // The decision's effects: the standby workers' target, the pin state (caller only).
  void decide(int extra);
  void set_target(int n);
  // Participant `self` follows the pool's pin state: when pin_generation_ differs from `seen`
  // (its last look), pins itself to its CPU (odd) or restores the allowed set (even).
  void follow_pin(int self, uint32_t& seen) const;

  int size_ = 1;
  int max_size_ = 1;
  int cores_ = 1;
  bool adaptive_ = false;
  std::string start_failure_;
  SchedulePerturbation perturb_;
  PoolTrace* trace_ = nullptr;
  std::vector<std::thread> workers_;
  std::unique_ptr<Block[]> blocks_;  // [max_size_]
  // The caller's own state, on cache lines of its own: run() writes it every run, and no
  // worker reads it (were it beside what workers poll, each run would cost them a miss).
  struct alignas(64) CallerState {
    Use use;
    // The adaptive pool's samples: /proc/stat (-1: none), when the next is due, the readings
    // of the last one (ns: wall clock, this process's CPU time, the cores' idle time), the
    // use at it, and the standby workers decided.
    int stat_fd = -1;
    std::chrono::steady_clock::time_point next_sample{};
    bool sampled = false;
    double wall_ns = 0, own_ns = 0, idle_ns = 0;
    Use use_at_sample;
    int extra = 0;
    int forced_extra = -1;  // force_standby's decision, -1: the samples'
    uint32_t pin_seen = 0;  // the pin state the caller follows (kPinCaller)
  } caller_;
  std::vector<int> pin_cpus_;  // pin_cpus(); set before any worker starts
  // Read by workers: the next run's participants (a standby worker with self >= target_
  // sleeps on standby_wake_), and how many microseconds an idle poll spins,
  // the rest yields (kPoll with at most one participant a core, 0 above). A fixed pool never
  // writes them after its workers start.
  alignas(64) std::atomic<int> target_{1};
  std::atomic<int> poll_us_{0};
  // The pin state: bumped each time pinning starts or stops, so odd while pinned; written by
  // the caller before it opens a run (decide), read by participants as they join one.
  std::atomic<uint32_t> pin_generation_{0};
  alignas(64) std::atomic<uint64_t> generation_{0};  // bumped when a run opens
  alignas(64) std::atomic<int64_t> finished_{0};     // chunks of the open run done
  std::atomic<int> active_{0};                       // workers inside the open run
  std::mutex mutex_;  // guards the fields below, joining a run, and the sleep of workers
  std::condition_variable wake_;
  std::condition_variable standby_wake_;
  FunctionRef<void(int64_t)> task_;  // the open run's task
  int64_t chunks_ = 0;
  int run_size_ = 1;   // the open run's participants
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
