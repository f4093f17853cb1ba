// The adaptive pool's pinning (parallel.h): while its standby workers run, each worker is on
// one CPU of the process's allowed set, spread over them; once they leave, every thread has the
// whole allowed set back; a fixed pool, and the adaptive one on an idle machine, pin nothing.
// Each thread's affinity is read back from the kernel (sched_getaffinity), from inside the
// tasks and, for the workers asleep on standby, by thread id from /proc/self/task.
#include <doctest/doctest.h>

#include <dirent.h>
#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "glint/core/parallel.h"

using glint::ThreadPool;

namespace {

// Thread `tid`'s affinity (0: the calling thread) as CPU ids; empty when it cannot be read.
std::vector<int> affinity_of(pid_t tid) {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(tid, sizeof set, &set) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

pid_t own_tid() { return pid_t(syscall(SYS_gettid)); }

// Every thread of this process but the calling one (the pool's workers: this test makes no
// other threads), with its affinity.
std::map<pid_t, std::vector<int>> other_threads() {
  std::map<pid_t, std::vector<int>> out;
  DIR* dir = opendir("/proc/self/task");
  if (!dir) return out;
  const pid_t self = own_tid();
  while (const dirent* e = readdir(dir)) {
    const pid_t tid = pid_t(std::atoi(e->d_name));
    if (tid > 0 && tid != self) out[tid] = affinity_of(tid);
  }
  closedir(dir);
  return out;
}

// One run of `chunks` chunks of about 300 us each; the affinity each thread read in its chunks.
std::map<pid_t, std::set<std::vector<int>>> run_and_read(ThreadPool& pool, int64_t chunks) {
  std::mutex mutex;
  std::map<pid_t, std::set<std::vector<int>>> seen;
  pool.run(chunks, [&](int64_t) {
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::microseconds(300)) {
    }
    const std::vector<int> mine = affinity_of(0);
    std::lock_guard lock(mutex);
    seen[own_tid()].insert(mine);
  });
  return seen;
}

// Runs until every worker thread's affinity satisfies `done` (the standby workers follow the
// pin state as they join a run or go back to sleep, after the caller's run may have returned),
// 10 s at most; returns the last reading.
template <class Done>
std::map<pid_t, std::vector<int>> run_until(ThreadPool& pool, Done done) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  std::map<pid_t, std::vector<int>> threads;
  do {
    run_and_read(pool, 2 * pool.max_size());
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    threads = other_threads();
  } while (!done(threads) && std::chrono::steady_clock::now() < give_up);
  return threads;
}

}  // namespace

TEST_CASE(
    "ThreadPool: the adaptive pool pins its workers while standby workers run, and only then") {
  const std::vector<int> allowed = affinity_of(0);
  REQUIRE(!allowed.empty());
  ThreadPool pool(0);
  if (!pool.adaptive() || allowed.size() < 2) {
    // One CPU allowed (or one core, or no /proc/stat): nothing to pin to.
    CHECK(pool.pin_cpus().empty());
    MESSAGE("no pinning here: " << allowed.size() << " CPUs allowed, adaptive " << pool.adaptive());
    return;
  }
  CHECK(pool.pin_cpus() == allowed);
  const int workers = pool.max_size() - 1;
  const auto all_whole = [&](const std::map<pid_t, std::vector<int>>& t) {
    return int(t.size()) == workers &&
           std::all_of(t.begin(), t.end(), [&](const auto& e) { return e.second == allowed; });
  };
  // Idle (the decision forced to no standby workers): nothing pinned, from any thread's view.
  pool.force_standby(0);
  for (const auto& [tid, views] : run_and_read(pool, 2 * pool.max_size()))
    for (const std::vector<int>& v : views) CHECK(v == allowed);
  CHECK(all_whole(other_threads()));

  // Standby workers in: every worker on one allowed CPU, worker i on the (i mod count)-th, so
  // as many workers on each CPU as the count gives (the pool does not say which thread is
  // which worker); the caller (kPinCaller off) keeps its set.
  pool.force_standby(pool.max_size() - pool.size());
  const auto all_pinned = [&](const std::map<pid_t, std::vector<int>>& t) {
    return int(t.size()) == workers &&
           std::all_of(t.begin(), t.end(), [](const auto& e) { return e.second.size() == 1; });
  };
  const std::map<pid_t, std::vector<int>> pinned = run_until(pool, all_pinned);
  REQUIRE(all_pinned(pinned));
  std::map<int, int> on_cpu;
  for (const auto& [tid, cpus] : pinned) {
    CHECK(std::find(allowed.begin(), allowed.end(), cpus[0]) != allowed.end());
    ++on_cpu[cpus[0]];
  }
  std::map<int, int> expected;
  for (int i = 1; i <= workers; ++i) ++expected[allowed[size_t(i) % allowed.size()]];
  CHECK(on_cpu == expected);
  CHECK(on_cpu.size() == std::min(allowed.size(), size_t(workers)));  // distinct CPUs
  // Seen from inside the tasks: a worker's chunks ran on its one CPU, the caller's on all.
  for (const auto& [tid, views] : run_and_read(pool, 4 * pool.max_size()))
    for (const std::vector<int>& v : views)
      if (tid == own_tid())
        CHECK(v == allowed);
      else
        CHECK(v == pinned.at(tid));
  CHECK(affinity_of(0) == allowed);

  // The standby workers leave: every thread, the ones asleep on standby included, has the
  // whole allowed set back.
  pool.force_standby(0);
  const std::map<pid_t, std::vector<int>> restored = run_until(pool, all_whole);
  CHECK(all_whole(restored));
  for (const auto& [tid, views] : run_and_read(pool, 2 * pool.max_size()))
    for (const std::vector<int>& v : views) CHECK(v == allowed);
  CHECK(affinity_of(0) == allowed);

  // And in again, and out: the state is followed each time it changes.
  pool.force_standby(pool.max_size() - pool.size());
  CHECK(all_pinned(run_until(pool, all_pinned)));
  pool.force_standby(0);
  CHECK(all_whole(run_until(pool, all_whole)));
}

TEST_CASE("ThreadPool: a fixed pool pins nothing, whatever it is told") {
  const std::vector<int> allowed = affinity_of(0);
  ThreadPool pool(3);
  CHECK(pool.pin_cpus().empty());
  pool.force_standby(2);  // ignored: the pool does not adapt
  for (int run = 0; run < 20; ++run)
    for (const auto& [tid, views] : run_and_read(pool, 12))
      for (const std::vector<int>& v : views) CHECK(v == allowed);
  for (const auto& [tid, cpus] : other_threads()) CHECK(cpus == allowed);
}
