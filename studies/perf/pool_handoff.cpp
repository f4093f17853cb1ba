// studies/perf/pool_handoff.cpp -- what one ThreadPool::run costs beside its chunks: back-to-back
// runs of C empty chunks on a pool of T threads (the workers polling between runs, as within a
// frame), the median over R repeats of the mean microseconds a run. For
// studies/perf/frame_overheads.py, which multiplies it by a frame's runs. Built by CMake:
// build/tools/pool_handoff.
//
// usage: pool_handoff [THREADS RUNS REPEATS]   (default 2 100000 7; chunk counts 2, 4, 8, 16)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "glint/core/parallel.h"

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 2;
  const int runs = argc > 2 ? std::atoi(argv[2]) : 100000;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 7;
  if (threads < 1 || runs < 1 || repeats < 1) {
    std::fprintf(stderr, "usage: pool_handoff [THREADS RUNS REPEATS] (each at least 1)\n");
    return 2;
  }
  glint::ThreadPool pool(threads);
  std::atomic<int64_t> sink{0};  // each chunk's one relaxed add: the chunks are not optimised away
  auto task = [&](int64_t c) { sink.fetch_add(c, std::memory_order_relaxed); };
  std::printf(
      "| chunks a run | us a run (median of %d repeats of %d runs; %d threads) |\n|---|---|\n",
      repeats, runs, pool.size());
  for (const int chunks : {2, 4, 8, 16}) {
    for (int w = 0; w < runs / 10; ++w) pool.run(chunks, task);  // warm: workers polling
    std::vector<double> us;
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < runs; ++i) pool.run(chunks, task);
      us.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
          runs);
    }
    std::sort(us.begin(), us.end());
    std::printf("| %d | %.3f (%.3f-%.3f) |\n", chunks, us[us.size() / 2], us.front(), us.back());
    std::fflush(stdout);
  }
  return sink.load() < 0;  // never: the sum of chunk indices
}
