// ThreadPool::run: every chunk exactly once, each participant's own block first, stealing when
// a block is slow, the lowest failing chunk's exception, and many runs back to back (the
// blocks are reused by each run, so a worker left over from the previous run would show).
#include <doctest/doctest.h>

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "glint/core/parallel.h"

using glint::ThreadPool;

namespace {

// Two of 40 chunks throw: run() rethrows the lower one's exception.
void check_lowest_error(ThreadPool& pool) {
  try {
    pool.run(40, [&](int64_t c) {
      if (c == 33 || c == 12) throw std::runtime_error("chunk " + std::to_string(c));
    });
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "chunk 12");
  }
}

}  // namespace

TEST_CASE("ThreadPool::run runs every chunk exactly once, for any pool size and chunk count") {
  for (int threads : {1, 2, 3, 5}) {
    ThreadPool pool(threads);
    CHECK(pool.size() == threads);
    for (int64_t chunks : {0, 1, 2, 3, 4, 5, 7, 64, 257, 1000}) {
      std::vector<std::atomic<int>> count(size_t(chunks) + 1);
      pool.run(chunks, [&](int64_t c) {
        REQUIRE(c >= 0);
        REQUIRE(c < chunks);
        count[size_t(c)].fetch_add(1);
      });
      for (int64_t c = 0; c < chunks; ++c) {
        INFO("threads " << threads << ", chunks " << chunks << ", chunk " << c);
        CHECK(count[size_t(c)].load() == 1);
      }
      CHECK(count[size_t(chunks)].load() == 0);
    }
  }
}

TEST_CASE("ThreadPool::run on a perturbed schedule: every chunk exactly once, errors as ever") {
  for (int threads : {2, 3, 7}) {
    ThreadPool pool(threads, {uint64_t(threads), 30});
    for (int64_t chunks : {1, 2, 7, 64, 257}) {
      std::vector<std::atomic<int>> count(static_cast<size_t>(chunks));
      pool.run(chunks, [&](int64_t c) { count[size_t(c)].fetch_add(1); });
      for (int64_t c = 0; c < chunks; ++c) {
        INFO("threads " << threads << ", chunks " << chunks << ", chunk " << c);
        CHECK(count[size_t(c)].load() == 1);
      }
    }
    check_lowest_error(pool);
  }
}

TEST_CASE("ThreadPool::run: thousands of back-to-back runs, each sees only its own task") {
  ThreadPool pool(3);
  std::vector<int64_t> out(97);
  for (int run = 0; run < 3000; ++run) {
    const int64_t chunks = 1 + run % 97;
    pool.run(chunks, [&, run](int64_t c) { out[size_t(c)] = run * 1000 + c; });
    bool ok = true;
    for (int64_t c = 0; c < chunks; ++c) ok = ok && out[size_t(c)] == run * 1000 + c;
    REQUIRE_MESSAGE(ok, "run " << run);
  }
}

TEST_CASE(
    "ThreadPool: with more threads than cores, the waits between back-to-back runs do not sleep") {
  // A pool with one thread more than the cores, as a default that oversubscribes would make.
  // Its idle threads poll for a while (yielding the core) before they sleep, as a pool of at
  // most one thread a core does: a pool whose waits slept at once paid a wake-up a run, and
  // every worker's sleep is a voluntary context switch of this process (getrusage's ru_nvcsw;
  // a yield is not one). Back to back, the runs come microseconds apart, so only a thread
  // that lost its core for the whole poll sleeps; before, 2000 runs made about 2000 (T - 1).
  const int threads = int(std::max(1u, std::thread::hardware_concurrency())) + 1;
  ThreadPool pool(threads);
  REQUIRE(pool.size() == threads);
  const auto voluntary_switches = [] {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return int64_t(u.ru_nvcsw);
  };
  // Chunks of a few microseconds each, so that every worker joins the run before it ends
  // (with empty chunks the caller ran them all while the workers were still waking, and a
  // worker that never caught a run open never waited long enough to sleep either).
  const int64_t chunks = 4 * threads;
  std::vector<std::atomic<int64_t>> out(static_cast<size_t>(chunks));
  const auto run_once = [&](int run) {
    pool.run(chunks, [&](int64_t c) {
      const auto t0 = std::chrono::steady_clock::now();
      while (std::chrono::steady_clock::now() - t0 < std::chrono::microseconds(2)) {
      }
      out[size_t(c)].fetch_add(run, std::memory_order_relaxed);
    });
  };
  for (int run = 0; run < 100; ++run) run_once(run);  // every worker has started and joined
  const int runs = 2000;
  const int64_t before = voluntary_switches();
  for (int run = 0; run < runs; ++run) run_once(run);
  const int64_t slept = voluntary_switches() - before;
  INFO(threads << " threads, " << runs << " runs: " << slept << " voluntary context switches");
  CHECK(slept < runs / 4);
}

TEST_CASE("ThreadPool::run: a participant takes its own contiguous block front to back") {
  // The caller is participant 0 and owns chunks [0, 8) of 16 on a pool of 2. Whatever the
  // timing, the chunks of its own block that it ran are 0, 1, ..., m - 1 in that order (a
  // thief takes from the back), and the ones it stole from the worker's block [8, 16) come
  // back to front. A pool that hands out chunks in one global order fails this.
  ThreadPool pool(2);
  const std::thread::id caller = std::this_thread::get_id();
  for (int rep = 0; rep < 50; ++rep) {
    std::vector<int64_t> by_caller;
    pool.run(16, [&](int64_t c) {
      const auto t0 = std::chrono::steady_clock::now();
      while (std::chrono::steady_clock::now() - t0 < std::chrono::microseconds(20)) {
      }
      if (std::this_thread::get_id() == caller) by_caller.push_back(c);  // only the caller
    });
    size_t k = 0;
    for (; k < by_caller.size() && by_caller[k] < 8; ++k) CHECK(by_caller[k] == int64_t(k));
    for (size_t j = k; j < by_caller.size(); ++j) {
      CHECK(by_caller[j] >= 8);
      if (j + 1 < by_caller.size()) CHECK(by_caller[j] > by_caller[j + 1]);
    }
  }
}

TEST_CASE("ThreadPool::run: a slow block is finished by the other participants") {
  // Chunks 0..3 (the caller's block when 4 participants share 16 chunks) are slow; the run
  // must still complete, and the other threads must have taken some of the caller's chunks.
  ThreadPool pool(4);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> caller_block_by_others{0};
  std::vector<std::atomic<int>> count(16);
  pool.run(16, [&](int64_t c) {
    count[size_t(c)].fetch_add(1);
    if (c < 4) {
      if (std::this_thread::get_id() != caller) caller_block_by_others.fetch_add(1);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  for (auto& n : count) CHECK(n.load() == 1);
  CHECK(caller_block_by_others.load() > 0);
}

TEST_CASE("PoolTrace::times: a run's tail is the time after the first thread found no work") {
  // The caller's block starts with chunk 0 (two participants, 8 chunks): it waits for the
  // other seven, 10 ms each, which the worker runs (its own block, then the rest of the
  // caller's), and then sleeps 60 ms. The worker has found no chunk left from the moment the
  // seventh was done, so the run's tail is about those 60 ms, after the seven's 70.
  ThreadPool pool(2);
  const auto slow_last = [&] {
    std::atomic<int> done{0};
    pool.run(8, [&](int64_t c) {
      if (c != 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        done.fetch_add(1);
        return;
      }
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (done.load() < 7 && std::chrono::steady_clock::now() < give_up)
        std::this_thread::yield();
      std::this_thread::sleep_for(std::chrono::milliseconds(60));
    });
  };
  glint::PoolTrace trace;
  trace.events.resize(size_t(pool.max_size()));
  // Off (the default): nothing traced, the counts as ever.
  slow_last();
  CHECK(pool.use().runs == 1);
  CHECK(trace.times().runs == 0);
  pool.set_trace(&trace);
  slow_last();
  const glint::PoolTrace::Times u = trace.times();
  CHECK(pool.use().runs == 2);
  CHECK(u.runs == 1);
  CHECK(u.wall_ns >= 130e6);
  // The worker may reach its end of the run late (descheduled), never before the seventh
  // chunk: half the sleep at least, and the seven chunks before it are not in it.
  CHECK(u.tail_ns >= 30e6);
  CHECK(u.wall_ns - u.tail_ns >= 70e6);
  // Every run's tail is its own: one taken from the run before would start 60 ms before this
  // run's end at least.
  pool.run(64, [](int64_t) {});
  const glint::PoolTrace::Times v = trace.times();
  CHECK(v.runs == 2);
  CHECK(v.tail_ns - u.tail_ns <= v.wall_ns - u.wall_ns);
  CHECK(v.tail_ns - u.tail_ns < 55e6);
  pool.set_trace(nullptr);
  pool.run(64, [](int64_t) {});
  CHECK(trace.times().runs == 2);
  CHECK(trace.times().wall_ns == v.wall_ns);
  trace.clear();
  CHECK(trace.times().runs == 0);
  CHECK(trace.events.size() == size_t(pool.max_size()));
}

TEST_CASE("PoolTrace: every traced run opens, ends and closes once, each chunk run once") {
  // The probe's events, per run: kOpen, kAllDone and kClose once each, by the caller, in that
  // order; every chunk started once (kOwn or kStolen) and finished (kChunkDone) by the same
  // participant, between its kJoin and its kLeave; on a perturbed schedule, so that chunks are
  // stolen too.
  for (int threads : {2, 3}) {
    ThreadPool pool(threads, glint::SchedulePerturbation{7, 30, false});
    glint::PoolTrace trace;
    trace.events.resize(size_t(pool.max_size()));
    pool.set_trace(&trace);
    const int kRuns = 20, kChunks = 37;
    for (int run = 0; run < kRuns; ++run) pool.run(kChunks, [](int64_t) {});
    pool.run(1, [](int64_t) {});  // inline: not traced
    pool.set_trace(nullptr);
    using Kind = glint::PoolTrace::Kind;
    struct Seen {
      int open = 0, all_done = 0, close = 0, stolen = 0;
      std::vector<int> started, finished;
    };
    std::map<uint64_t, Seen> runs;
    for (size_t p = 0; p < trace.events.size(); ++p) {
      int64_t running = -1;  // the chunk this participant is in
      bool in_run = false;
      for (const glint::PoolTrace::Event& e : trace.events[p]) {
        CHECK(e.participant == int(p));
        Seen& s = runs[e.run];
        s.started.resize(kChunks), s.finished.resize(kChunks);
        switch (e.kind) {
          case Kind::kOpen:
            CHECK(p == 0);
            CHECK(e.chunk == kChunks);
            CHECK(s.all_done + s.close == 0);
            ++s.open;
            break;
          case Kind::kJoin:
            CHECK(!in_run);
            in_run = true;
            break;
          case Kind::kOwn:
          case Kind::kStolen:
            REQUIRE((e.chunk >= 0 && e.chunk < kChunks));
            CHECK(in_run);
            CHECK(running == -1);
            running = e.chunk;
            ++s.started[size_t(e.chunk)];
            s.stolen += e.kind == Kind::kStolen;
            break;
          case Kind::kChunkDone:
            CHECK(e.chunk == running);
            if (running >= 0) ++s.finished[size_t(running)];
            running = -1;
            break;
          case Kind::kLeave:
            CHECK(in_run);
            CHECK(running == -1);
            in_run = false;
            break;
          case Kind::kAllDone:
            CHECK(p == 0);
            CHECK(s.open == 1);
            ++s.all_done;
            break;
          case Kind::kClose:
            CHECK(p == 0);
            CHECK(s.all_done == 1);
            ++s.close;
            break;
        }
      }
      CHECK(!in_run);
    }
    CHECK(runs.size() == size_t(kRuns));
    int stolen = 0;
    for (const auto& [g, s] : runs) {
      CHECK(s.open == 1);
      CHECK(s.all_done == 1);
      CHECK(s.close == 1);
      for (int c = 0; c < kChunks; ++c) {
        CHECK(s.started[size_t(c)] == 1);
        CHECK(s.finished[size_t(c)] == 1);
      }
      stolen += s.stolen;
    }
    CHECK(stolen > 0);  // the perturbed schedule makes thieves
    CHECK(trace.times().runs == kRuns);
  }
}

TEST_CASE("ThreadPool::run rethrows the lowest-numbered failing chunk's exception") {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    std::atomic<int> ran{0};
    try {
      pool.run(50, [&](int64_t c) {
        ran.fetch_add(1);
        if (c == 41 || c == 17 || c == 30) throw std::runtime_error("chunk " + std::to_string(c));
      });
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "chunk 17");
    }
    CHECK(ran.load() == 50);  // the other chunks still ran
    // The pool is usable afterwards.
    std::atomic<int> after{0};
    pool.run(10, [&](int64_t) { after.fetch_add(1); });
    CHECK(after.load() == 10);
  }
}

TEST_CASE("parallel_for covers 0 .. n-1 in chunks whose boundaries depend on n and grain only") {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (int64_t n : {0, 1, 9, 10, 11, 1000}) {
      std::vector<int> hits(size_t(n), 0);
      std::vector<std::pair<int64_t, int64_t>> ranges(size_t(n / 10 + 1), {-1, -1});
      glint::parallel_for(pool, n, 10, [&](int64_t b, int64_t e) {
        ranges[size_t(b / 10)] = {b, e};
        for (int64_t i = b; i < e; ++i) ++hits[size_t(i)];
      });
      for (int64_t i = 0; i < n; ++i) CHECK(hits[size_t(i)] == 1);
      for (int64_t b = 0; b < n; b += 10)
        CHECK(ranges[size_t(b / 10)] == std::make_pair(b, std::min(n, b + 10)));
    }
  }
}

TEST_CASE("ThreadPool: the default pool keeps standby workers beside one thread a core") {
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  ThreadPool pool(0);
  CHECK(pool.size() == cores);
  CHECK(pool.adaptive() == (cores > 1));
  CHECK(pool.max_size() == (cores > 1 ? cores + glint::kMaxStandby : 1));
  ThreadPool fixed(2);  // --threads N: N and no more
  CHECK(!fixed.adaptive());
  CHECK(fixed.max_size() == 2);
  // Whatever it decides run by run, every chunk runs once.
  for (int run = 0; run < 200; ++run) {
    std::vector<std::atomic<int>> count(37);
    pool.run(37, [&](int64_t c) { count[size_t(c)].fetch_add(1); });
    bool once = true;
    for (auto& n : count) once = once && n.load() == 1;
    REQUIRE_MESSAGE(once, "run " << run);
  }
  const ThreadPool::Use use = pool.use();
  CHECK(use.runs == (cores > 1 ? 200 : 0));
  CHECK(use.participants >= use.runs * cores);  // never fewer than one a core
  CHECK(use.participants <= use.runs * pool.max_size());
}

TEST_CASE("ThreadPool: a schedule whose thread count changes run by run runs every chunk once") {
  // SchedulePerturbation::resize draws each run's participants from 1 to max_size(): standby
  // workers are woken for one run and sent back to sleep for the next, as the adaptive pool
  // does when a core is taken and freed. Chunks of a few microseconds, so that every
  // participant of a run joins it.
  for (int threads : {2, 3}) {
    ThreadPool pool(threads, {uint64_t(40 + threads), 10, true});
    REQUIRE(pool.max_size() == threads + glint::kMaxStandby);
    std::mutex mutex;
    std::vector<std::thread::id> seen;
    for (int run = 0; run < 300; ++run) {
      const int64_t chunks = 1 + run % 61;
      std::vector<std::atomic<int>> count(static_cast<size_t>(chunks));
      pool.run(chunks, [&](int64_t c) {
        const auto t0 = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() - t0 < std::chrono::microseconds(3)) {
        }
        REQUIRE(c >= 0);
        REQUIRE(c < chunks);
        count[size_t(c)].fetch_add(1);
        std::lock_guard lock(mutex);
        if (std::find(seen.begin(), seen.end(), std::this_thread::get_id()) == seen.end())
          seen.push_back(std::this_thread::get_id());
      });
      bool once = true;
      for (auto& n : count) once = once && n.load() == 1;
      REQUIRE_MESSAGE(once, "threads " << threads << ", run " << run);
    }
    const ThreadPool::Use use = pool.use();
    INFO("threads " << threads << ": " << use.runs << " pooled runs, " << use.participants
                    << " participants, " << seen.size() << " threads ran chunks");
    // The sizes changed: some runs used fewer participants than the pool has, and some more.
    CHECK(use.participants > use.runs * 1);
    CHECK(use.participants < use.runs * pool.max_size());
    // The standby workers took part (more threads ran chunks than a run of size() has).
    CHECK(int(seen.size()) > threads);
    CHECK(int(seen.size()) <= pool.max_size());
    check_lowest_error(pool);
  }
}

namespace {

// One 200 ms window of a simulated fair scheduler: `participants` threads of this process,
// each runnable a fraction `busy` of the time, and `others` threads of other processes,
// always runnable, on `cores` cores; every runnable thread gets the same share of a core.
glint::LoadWindow fair_window(int cores, double participants, double busy, double others) {
  const double wall = 200e6, runnable = participants * busy + others;
  const double share = runnable > cores ? cores / runnable : 1.0;  // of a core, each
  glint::LoadWindow w;
  w.wall_ns = wall;
  w.own_ns = participants * busy * share * wall;
  w.busy_ns = std::min(runnable, double(cores)) * wall;
  w.participants = participants;
  return w;
}

}  // namespace

TEST_CASE("adaptive_extra: standby workers while other processes take cores, none while idle") {
  using glint::adaptive_extra;
  using glint::LoadWindow;
  // Two cores, two participants always runnable: idle, from either decision.
  CHECK(adaptive_extra(2, 0, fair_window(2, 2, 1, 0)) == 0);
  CHECK(adaptive_extra(2, 2, fair_window(2, 2, 1, 0)) == 0);
  // Idle at four participants too: their waits for each other are not another process's.
  CHECK(adaptive_extra(2, 2, fair_window(2, 4, 1, 0)) == 0);
  // A tick's rounding puts the busy time below the process's own: no others.
  CHECK(adaptive_extra(2, 2, LoadWindow{200e6, 400e6, 390e6, 2}) == 0);
  // One busy process beside two participants: each gets 2/3 of a core, k = 1.
  CHECK(adaptive_extra(2, 0, fair_window(2, 2, 1, 1)) == 2);
  // Beside four: 2/5 each, still one other thread, so the standby workers stay.
  CHECK(adaptive_extra(2, 2, fair_window(2, 4, 1, 1)) == 2);
  // A frame half serial (its threads runnable half the time) beside the busy process: k > 1.
  CHECK(adaptive_extra(2, 0, fair_window(2, 2, 0.5, 1)) == 2);
  // A process runnable 0.6 of the time beside three participants: k = 0.6, one standby worker.
  CHECK(adaptive_extra(2, 0, fair_window(2, 3, 1, 0.6)) == 1);
  // k between 0.25 and 0.5 (here 0.35): the decision stands, either way.
  const LoadWindow between{200e6, 340e6, 399.5e6, 2};
  CHECK(adaptive_extra(2, 0, between) == 0);
  CHECK(adaptive_extra(2, 2, between) == 2);
  // No pooled run in the window, this process nearly absent, figures not finite: it stands.
  CHECK(adaptive_extra(2, 2, LoadWindow{200e6, 400e6, 400e6, 0}) == 2);
  CHECK(adaptive_extra(2, 1, LoadWindow{200e6, 5e6, 400e6, 2}) == 1);
  CHECK(adaptive_extra(2, 1, LoadWindow{200e6, std::nan(""), 400e6, 2}) == 1);
  CHECK(adaptive_extra(2, 0, LoadWindow{200e6, 300e6, HUGE_VAL, 2}) == 0);
  // Never more than max_extra, never any where none are kept.
  CHECK(adaptive_extra(2, 0, fair_window(2, 2, 1, 6)) == 2);
  CHECK(adaptive_extra(0, 0, fair_window(2, 2, 1, 6)) == 0);
  // Many cores, one busy process beside 16 participants: k = 1, two standby workers.
  CHECK(adaptive_extra(2, 0, fair_window(16, 16, 1, 1)) == 2);
}

TEST_CASE(
    "adaptive_extra over time: standby workers join while a core is taken, leave once it "
    "is free, and do not flap in between") {
  // share6's pool read its workers' runqueue waits, which counted the standby workers' own
  // waits for each other as another process; it had to go back to one participant a core
  // every 500 ms to look. Read from the machine's accounts, the decision holds at four.
  int extra = 0, first_loaded_at4 = -1, back_at = -1, flips = 0;
  for (int t = 0; t < 100; ++t) {  // windows of 200 ms
    const bool busy_process = t >= 10 && t < 60;
    const int before = extra;
    extra = glint::adaptive_extra(2, extra, fair_window(2, 2 + extra, 0.9, busy_process ? 1 : 0));
    flips += extra != before;
    if (t < 10) CHECK(extra == 0);
    if (busy_process && extra == 2 && first_loaded_at4 < 0) first_loaded_at4 = t;
    if (busy_process && first_loaded_at4 >= 0) CHECK(extra == 2);
    if (t >= 60 && extra == 0 && back_at < 0) back_at = t;
    if (back_at >= 0) CHECK(extra == 0);
  }
  CHECK(first_loaded_at4 == 10);
  CHECK(back_at == 60);
  CHECK(flips == 2);
}
