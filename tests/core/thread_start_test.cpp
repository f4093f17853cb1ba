// A ThreadPool whose threads cannot all start (issue 26: a pids limit, RLIMIT_NPROC, an
// address space too small for the stacks) runs with those that did: no hang, no throw, the
// same results. At e223b93 the constructor threw after some workers started and the process
// hung in pthread_cond_destroy while unwinding.
#include <doctest/doctest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "glint/core/parallel.h"

namespace {

// This process's virtual size in bytes (/proc/self/status VmSize), 0 when unknown.
std::uint64_t virtual_size() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmSize:", 0) == 0) return std::stoull(line.substr(7)) * 1024;
  return 0;
}

// In a child: under an address space with room for a few thread stacks only, a pool of 1000
// threads. Exit 0 when it has fewer, says why, and computes what a pool of 1 computes.
[[noreturn]] void child() {
  struct rlimit as {};
  as.rlim_cur = as.rlim_max = virtual_size() + (std::uint64_t(48) << 20);
  if (setrlimit(RLIMIT_AS, &as) != 0) _exit(10);
  int code = 0;
  {
    glint::ThreadPool pool(1000);
    if (!(pool.size() > 0 && pool.size() < 1000)) code = 11;
    if (pool.start_failure().rfind("started " + std::to_string(pool.size()) + " of 1000 threads (",
                                   0) != 0)
      code = 12;
    std::vector<std::int64_t> out(10000, 0);
    glint::parallel_for(pool, 10000, 7, [&](std::int64_t b, std::int64_t e) {
      for (std::int64_t i = b; i < e; ++i) out[std::size_t(i)] = i * i;
    });
    for (std::int64_t i = 0; i < 10000; ++i)
      if (out[std::size_t(i)] != i * i) code = 13;
  }  // the pool's destructor joins what started
  _exit(code);
}

}  // namespace

TEST_CASE("ThreadPool: threads that cannot start leave a smaller pool, never a hang") {
#if defined(__SANITIZE_ADDRESS__)
  // ASan reserves terabytes of address space for its shadow: no RLIMIT_AS can hold it.
  MESSAGE("skipped under AddressSanitizer (an address-space limit cannot apply)");
  return;
#endif
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) child();
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  pid_t done = 0;
  while ((done = waitpid(pid, &status, WNOHANG)) == 0 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (done == 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL("the pool hung (killed after 60 s)");
  }
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}
