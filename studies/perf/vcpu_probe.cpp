// studies/perf/vcpu_probe.cpp -- how the machine's first two CPUs share work and data, for
// reading glint's 2-thread timings (docs/performance.md, session 27): the 128 x 128 sphere's
// frame runs no faster at 2 threads than at 1 on the VM glint is timed on, where the 512 x 512
// one runs 1.7 times faster. Four probes, the two threads pinned to CPU 0 and CPU 1:
//
//  1. ping-pong: one cache line handed back and forth, ns one way;
//  2. remote lines: 128 KiB that CPU 1 wrote, read by CPU 0 in a random line order, ns a line,
//     against 128 KiB CPU 0 wrote itself;
//  3. writes beside writes: CPU 0 reads and writes its own buffer of S KiB at scattered
//     offsets, while CPU 1 sleeps, and while CPU 1 does the same to its own buffer: the ratio
//     (private buffers, each in its own mapping 4 MiB from the other: with the two buffers
//     side by side the stride prefetcher of one CPU fetched lines of the other's, and the
//     64 KiB case ran 25 times slower; the buffers of glint's threads are not apart so);
//  4. arithmetic beside arithmetic: the same with twelve independent integer additions a loop
//     iteration (the core's adders busy: two hyperthreads of one core would halve it).
//
// usage: vcpu_probe [REPEATS]   (default 5; the median of the repeats is printed)
//        vcpu_probe --handoff [REPEATS]   (probe 1 alone: its median in ns, a bare number, for
//        studies/perf/core_states.py, which classes each of its rounds by it)
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

double ns_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double ping_pong() {
  alignas(64) std::atomic<int64_t> flag{0};
  constexpr int64_t kRounds = 200000;
  std::thread other([&] {
    pin(1);
    for (int64_t i = 0; i < kRounds; ++i) {
      while (flag.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      flag.store(2 * i + 2, std::memory_order_release);
    }
  });
  const auto t0 = Clock::now();
  for (int64_t i = 0; i < kRounds; ++i) {
    flag.store(2 * i + 1, std::memory_order_release);
    while (flag.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const double ns = ns_since(t0) / (2 * kRounds);
  other.join();
  return ns;
}

// ns a line: CPU 0 reads `lines` lines in a random order, last written by CPU `writer`.
double line_reads(int writer) {
  constexpr size_t kLines = 2048;  // 128 KiB
  std::vector<int64_t> buf(kLines * 8);
  std::vector<size_t> order(kLines);
  std::iota(order.begin(), order.end(), size_t(0));
  std::shuffle(order.begin(), order.end(), std::mt19937(1));
  auto fill = [&] {
    for (size_t i = 0; i < buf.size(); ++i) buf[i] = int64_t(i);
  };
  if (writer == 0) {
    fill();
  } else {
    std::thread w([&] {
      pin(writer);
      fill();
    });
    w.join();
  }
  int64_t sum = 0;
  const auto t0 = Clock::now();
  for (size_t k : order) sum += buf[k * 8];
  const double ns = ns_since(t0) / kLines;
  return sum == 42 ? ns + 1e-9 : ns;  // (sum used)
}

// Scattered reads and writes of one's own buffer (len a power of two), or independent additions.
int64_t scatter(int64_t* buf, int64_t len, int64_t n) {
  int64_t s = 0;
  for (int64_t i = 0; i < n; ++i) {
    s += buf[(i * 7919) & (len - 1)];
    buf[(i * 104729) & (len - 1)] = s;
  }
  return s;
}
int64_t add_chain(int64_t n) {
  int64_t a[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  for (int64_t i = 0; i < n; ++i) {
    a[0] += i, a[1] += i, a[2] += i, a[3] += i, a[4] += i, a[5] += i;
    a[6] += i, a[7] += i, a[8] += i, a[9] += i, a[10] += i, a[11] += i;
    asm volatile("" : "+r"(a[0]), "+r"(a[1]), "+r"(a[2]), "+r"(a[3]), "+r"(a[4]), "+r"(a[5]));
    asm volatile("" : "+r"(a[6]), "+r"(a[7]), "+r"(a[8]), "+r"(a[9]), "+r"(a[10]), "+r"(a[11]));
  }
  int64_t s = 0;
  for (int64_t x : a) s += x;
  return s;
}

// CPU 0's time for `work` with CPU 1 asleep, and with CPU 1 running `beside`: their ratio.
template <class Work, class Beside>
double beside_ratio(Work work, Beside beside) {
  std::atomic<int> mode{0};
  std::atomic<bool> stop{false};
  std::thread other([&] {
    pin(1);
    int64_t s = 0;
    while (!stop.load()) {
      if (mode.load() == 0)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      else
        s += beside();
    }
    if (s == 42) std::puts("");
  });
  double t[2];
  for (int m = 0; m < 2; ++m) {
    mode.store(m);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto t0 = Clock::now();
    const int64_t s = work();
    t[m] = ns_since(t0) + (s == 42 ? 1e-9 : 0.0);
  }
  stop.store(true);
  other.join();
  return t[1] / t[0];
}

}  // namespace

int main(int argc, char** argv) {
  const bool handoff_only = argc > 1 && std::string(argv[1]) == "--handoff";
  const int at = handoff_only ? 2 : 1;
  const int repeats = argc > at ? std::max(1, std::atoi(argv[at])) : 5;
  if (std::thread::hardware_concurrency() < 2 || !pin(0)) {
    std::fprintf(stderr, "vcpu_probe: needs CPUs 0 and 1\n");
    return 2;
  }
  if (handoff_only) {
    std::vector<double> pp;
    for (int r = 0; r < repeats; ++r) pp.push_back(ping_pong());
    std::printf("%.1f\n", median(pp));
    return 0;
  }
  std::vector<double> pp, remote, local;
  for (int r = 0; r < repeats; ++r) {
    pp.push_back(ping_pong());
    remote.push_back(line_reads(1));
    local.push_back(line_reads(0));
  }
  std::printf("| probe (CPU 0, with CPU 1; median of %d) | value |\n|---|---|\n", repeats);
  std::printf("| a cache line handed between the CPUs, one way | %.0f ns |\n", median(pp));
  std::printf(
      "| 128 KiB in a random line order, written by CPU 1 / by CPU 0 | %.1f / %.1f ns a line |\n",
      median(remote), median(local));
  for (int64_t kib : {16, 64, 128, 512}) {
    const int64_t len = kib * 1024 / 8;
    constexpr size_t kApart = size_t(4) << 20;  // each buffer at the start of its own 4 MiB
    void* region =
        mmap(nullptr, 2 * kApart, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (region == MAP_FAILED) {
      std::fprintf(stderr, "vcpu_probe: mmap failed\n");
      return 2;
    }
    int64_t* a = static_cast<int64_t*>(region);
    int64_t* b = reinterpret_cast<int64_t*>(static_cast<char*>(region) + kApart);
    std::fill(a, a + len, 1), std::fill(b, b + len, 2);
    std::vector<double> ratio;
    for (int r = 0; r < repeats; ++r)
      ratio.push_back(beside_ratio([&] { return scatter(a, len, 4000000); },
                                   [&] { return scatter(b, len, 100000); }));
    munmap(region, 2 * kApart);
    std::printf(
        "| scattered reads and writes of its own %lld KiB, CPU 1 doing the same to its own: time / "
        "alone | %.2f |\n",
        static_cast<long long>(kib), median(ratio));
  }
  std::vector<double> ratio;
  for (int r = 0; r < repeats; ++r)
    ratio.push_back(
        beside_ratio([&] { return add_chain(40000000); }, [&] { return add_chain(100000); }));
  std::printf(
      "| twelve independent integer additions a loop, CPU 1 doing the same: time / alone | %.2f "
      "|\n",
      median(ratio));
  return 0;
}
