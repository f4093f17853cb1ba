// The memory budget's default (glint/core/memory_budget.h): the lowest of the machine's
// memory, the cgroup's limit (v2 and v1) and the address-space limit, each named.
#include <doctest/doctest.h>

#include <sys/resource.h>

#include "glint/core/error.h"
#include "glint/core/memory_budget.h"

namespace glint {
namespace {

constexpr std::uint64_t kGiB = std::uint64_t(1) << 30;

TEST_CASE("memory budget: 3/4 of the lowest limit, named after it") {
  MemoryLimits m;
  m.physical = 16 * kGiB;
  CHECK(default_memory_budget(m).bytes == 12 * kGiB);
  CHECK(default_memory_budget(m).source ==
        "3/4 of this machine's memory; raise it with --max-memory");
  m.cgroup_v2 = 8 * kGiB;
  CHECK(default_memory_budget(m).bytes == 6 * kGiB);
  CHECK(default_memory_budget(m).source.rfind("3/4 of the cgroup's memory.max", 0) == 0);
  m.cgroup_v1 = 4 * kGiB;
  CHECK(default_memory_budget(m).bytes == 3 * kGiB);
  CHECK(default_memory_budget(m).source.rfind("3/4 of the cgroup's memory.limit_in_bytes", 0) == 0);
  m.address_space = 2 * kGiB;
  CHECK(default_memory_budget(m).bytes == kGiB + kGiB / 2);
  CHECK(default_memory_budget(m).source.rfind("3/4 of the address-space limit RLIMIT_AS", 0) == 0);
  m.cgroup_v2 = kGiB;  // the lowest wins whichever it is
  CHECK(default_memory_budget(m).bytes == 3 * kGiB / 4);
  CHECK(default_memory_budget(m).source.rfind("3/4 of the cgroup's memory.max", 0) == 0);
}

TEST_CASE("memory budget: cgroup files as the kernel writes them") {
  CHECK(parse_cgroup_limit("max\n") == std::nullopt);                  // v2, no limit
  CHECK(parse_cgroup_limit("536870912\n") == 536870912u);              // v2 and v1
  CHECK(parse_cgroup_limit("9223372036854771712\n") == std::nullopt);  // v1, no limit
  CHECK(parse_cgroup_limit("") == std::nullopt);
  CHECK(parse_cgroup_limit("0\n") == std::nullopt);
  CHECK(parse_cgroup_limit("garbage") == std::nullopt);
}

TEST_CASE("memory budget: this process's address-space limit is read") {
#if defined(__SANITIZE_ADDRESS__)
  // ASan reserves terabytes of shadow address space: any RLIMIT_AS this test could set makes
  // its next allocation fail (tools/test.sh --sanitize). Checked in the plain build.
  MESSAGE("not under AddressSanitizer: its shadow does not fit an address-space limit");
  return;
#endif
  struct rlimit saved {};
  REQUIRE(getrlimit(RLIMIT_AS, &saved) == 0);
  if (saved.rlim_max != RLIM_INFINITY && saved.rlim_max < 64 * kGiB) return;  // cannot raise
  struct rlimit lowered = saved;
  lowered.rlim_cur = 64 * kGiB;  // far above what this test uses
  REQUIRE(setrlimit(RLIMIT_AS, &lowered) == 0);
  const MemoryLimits m = read_memory_limits();
  REQUIRE(setrlimit(RLIMIT_AS, &saved) == 0);
  CHECK(m.address_space == 64 * kGiB);
  CHECK(read_memory_limits().address_space == (saved.rlim_cur == RLIM_INFINITY
                                                   ? std::nullopt
                                                   : std::optional<std::uint64_t>(saved.rlim_cur)));
}

TEST_CASE("memory budget: sizes and refusals") {
  CHECK(parse_memory_size("512M") == 512u << 20);
  CHECK(parse_memory_size("8G") == 8 * kGiB);
  CHECK(parse_memory_size("1MiB") == 1u << 20);
  CHECK(parse_memory_size("12Q") == std::nullopt);
  CHECK(parse_memory_size("") == std::nullopt);
  CHECK(format_bytes(3 * kGiB / 2) == "1.5 GiB");
  const MemoryBudget b{1u << 20, "--max-memory"};
  CHECK_NOTHROW(require_within(b, 1u << 20, "x.json", "its document"));
  CHECK_THROWS_WITH_AS(require_within(b, 3u << 20, "x.json", "its document"),
                       "x.json: its document needs about 3.0 MiB (3145728 bytes), over the "
                       "memory budget of 1.0 MiB (--max-memory)",
                       MemoryBudgetError);
}

}  // namespace
}  // namespace glint
