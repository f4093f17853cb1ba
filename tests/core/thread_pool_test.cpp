// ThreadPool::run: every chunk exactly once, each participant's own block first, stealing when
// a block is slow, the lowest failing chunk's exception, and many runs back to back (the
// blocks are reused by each run, so a worker left over from the previous run would show).
#include <doctest/doctest.h>

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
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

TEST_CASE("adaptive_extra: standby workers while other processes take cores, none while idle") {
  using glint::adaptive_extra;
  const double ms = 1e6;
  // Two cores, two participants, the workers always on a core: idle.
  CHECK(adaptive_extra(2, 2, 0, 2, 40 * ms, 0.1 * ms) == 0);
  CHECK(adaptive_extra(2, 2, 2, 2, 40 * ms, 0.1 * ms) == 0);
  // One busy process beside two participants: each gets 2/3 of a core (waits 1/3).
  CHECK(adaptive_extra(2, 2, 0, 2, 26.7 * ms, 13.3 * ms) == 2);
  // Four participants beside it: 2/5 each, still one other thread; without it 1/2, none.
  CHECK(adaptive_extra(2, 2, 2, 4, 16 * ms, 24 * ms) == 2);
  CHECK(adaptive_extra(2, 2, 2, 4, 20 * ms, 20 * ms) == 0);
  // Three participants, half a core's worth of others (4/7 each): one standby worker.
  CHECK(adaptive_extra(2, 2, 0, 3, 22.86 * ms, 17.14 * ms) == 1);
  // Between 0.2 and 0.4 others: the decision stands (either way).
  CHECK(adaptive_extra(2, 2, 0, 2, 34.5 * ms, 5.5 * ms) == 0);  // others 0.32
  CHECK(adaptive_extra(2, 2, 2, 2, 34.5 * ms, 5.5 * ms) == 2);
  // Too little seen (the pool was idle), or unreadable figures: the decision stands.
  CHECK(adaptive_extra(2, 2, 2, 2, 3 * ms, 0) == 2);
  CHECK(adaptive_extra(2, 2, 1, 2, std::nan(""), 1 * ms) == 1);
  // Never more than max_extra, never any where none are kept.
  CHECK(adaptive_extra(2, 2, 0, 2, 10 * ms, 30 * ms) == 2);  // others 6
  CHECK(adaptive_extra(2, 0, 0, 2, 10 * ms, 30 * ms) == 0);
  // Many cores, one busy process beside 16 participants: others 1, two standby workers.
  CHECK(adaptive_extra(16, 2, 0, 16, 16 * 40 * ms * 16 / 17, 16 * 40 * ms / 17) == 2);
}

TEST_CASE(
    "AdaptiveSchedule: standby workers join while a core is taken and leave once it is free") {
  // A simulated machine, a sample every 20 ms: what a window reads depends on how many
  // participants ran in it. At 2 (one a core) the worker waits only for other processes: 1/3
  // of the time with one busy process, never without. At 4 its idle time is spent yielding to
  // the other workers, so it reads as waiting most of the time either way.
  glint::AdaptiveSchedule s;
  const double ms = 1e6;
  int n = 2;
  int at4_loaded = 0, loaded = 0, back_at = -1;
  for (int64_t t = 0; t < 4000; t += 20) {
    const bool busy_process = t >= 400 && t < 2000;
    const double run = n == 2 ? (busy_process ? 13.3 : 20.0) * ms : 1.0 * ms;
    const double wait = n == 2 ? (busy_process ? 6.7 : 0.0) * ms : 30.0 * ms;
    n = s.step(2, 2, 2, t, run, wait);
    REQUIRE((n == 2 || n == 4));
    if (t < 400) CHECK(n == 2);  // idle: one a core
    if (busy_process && t >= 440) ++loaded, at4_loaded += n == 4;
    if (t >= 2000 && n == 2 && back_at < 0) back_at = int(t);
    if (back_at >= 0) CHECK(n == 2);  // once back, it stays
  }
  INFO(at4_loaded << " of " << loaded << " loaded windows at 4; back at 2 at " << back_at);
  CHECK(at4_loaded >= loaded * 9 / 10);  // the probes: 1 window in 25
  CHECK(back_at >= 2000);
  CHECK(back_at <= 2000 + glint::AdaptiveSchedule::kProbeEvery + 40);
}
