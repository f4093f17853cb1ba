// ThreadPool::run: every chunk exactly once, each participant's own block first, stealing when
// a block is slow, the lowest failing chunk's exception, and many runs back to back (the
// blocks are reused by each run, so a worker left over from the previous run would show).
#include <doctest/doctest.h>

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "glint/core/parallel.h"

using glint::ThreadPool;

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
    try {
      pool.run(40, [&](int64_t c) {
        if (c == 33 || c == 12) throw std::runtime_error("chunk " + std::to_string(c));
      });
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "chunk 12");
    }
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
