// glint/core/memory_budget.h -- how much memory a run may take, and where that figure came
// from.
//
// Every command that reads input whose size it does not choose (a scene, a mesh, a JSON
// document, a report part) estimates what that input will allocate before allocating it
// and refuses a run over its budget with MemoryBudgetError (core/error.h: exit 2, one line
// naming what is too big and the budget's source). The budget is `--max-memory`, or by
// default 3/4 of the lowest of:
//   - the machine's physical memory (sysconf: _SC_PHYS_PAGES x _SC_PAGE_SIZE);
//   - the cgroup's limit: v2 /sys/fs/cgroup/memory.max, v1
//     /sys/fs/cgroup/memory/memory.limit_in_bytes (containers and CI runners);
//   - the address-space limit RLIMIT_AS (`ulimit -v`, `prlimit --as`): an allocation past it
//     fails as surely as one past the machine's memory.
// The quarter left over is for what no estimate counts: the kernel, other processes, and
// under RLIMIT_AS the address space that is reserved but not resident (thread stacks, the
// allocator's arenas). Sizes are in bytes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace glint {

struct MemoryBudget {
  std::uint64_t bytes = 0;
  std::string source;  // for messages: "--max-memory 512M", "3/4 of the cgroup's memory.max"
};

// What the default is derived from; a limit that is absent or unlimited is empty.
struct MemoryLimits {
  std::uint64_t physical = 0;
  std::optional<std::uint64_t> cgroup_v2, cgroup_v1, address_space;
};

// This process's limits, read now.
MemoryLimits read_memory_limits();

// 3/4 of the lowest of `limits`, its source naming which one it is.
MemoryBudget default_memory_budget(const MemoryLimits& limits);
MemoryBudget default_memory_budget();  // of read_memory_limits()

// The content of a cgroup limit file ("max\n", "9223372036854771712\n", "536870912\n"): the
// limit, or nothing for "max", unreadable text and v1's "unlimited" (anything at or above
// 2^62).
std::optional<std::uint64_t> parse_cgroup_limit(const std::string& text);

// "512M", "8G", "1048576" (bytes; K, M, G, T are powers of 1024; "MiB", "MB" read as M);
// nothing when unreadable.
std::optional<std::uint64_t> parse_memory_size(const std::string& text);

// "1.5 GiB", "12.0 MiB", "512 KiB"
std::string format_bytes(std::uint64_t bytes);

// Throws MemoryBudgetError(file, "", ...) when `need` bytes are over `budget`: "FILE: WHAT
// needs about X (N bytes), over the memory budget of Y (SOURCE)".
void require_within(const MemoryBudget& budget, std::uint64_t need, const std::string& file,
                    const std::string& what);

}  // namespace glint
