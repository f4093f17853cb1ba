#include "glint/core/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>

#include "glint/core/error.h"
#include "glint/core/input_file.h"

namespace glint {

namespace {

std::optional<std::uint64_t> read_cgroup_file(const char* path) {
  try {
    return parse_cgroup_limit(read_regular_file(path, 256));
  } catch (const InputError&) {
    return std::nullopt;  // no such file: not in that kind of cgroup
  }
}

}  // namespace

std::optional<std::uint64_t> parse_cgroup_limit(const std::string& text) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p == text.data() || v == 0) return std::nullopt;  // "max", junk
  // cgroup v1 writes "no limit" as the largest page-aligned signed 64-bit value.
  if (v >= (std::uint64_t(1) << 62)) return std::nullopt;
  return v;
}

MemoryLimits read_memory_limits() {
  MemoryLimits m;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  m.physical =
      pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : std::uint64_t(4) << 30;
  m.cgroup_v2 = read_cgroup_file("/sys/fs/cgroup/memory.max");
  m.cgroup_v1 = read_cgroup_file("/sys/fs/cgroup/memory/memory.limit_in_bytes");
  struct rlimit as {};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
    m.address_space = std::uint64_t(as.rlim_cur);
  return m;
}

MemoryBudget default_memory_budget(const MemoryLimits& limits) {
  std::uint64_t lowest = limits.physical;
  std::string source = "this machine's memory";
  auto consider = [&](const std::optional<std::uint64_t>& v, const char* what) {
    if (v && *v < lowest) lowest = *v, source = what;
  };
  consider(limits.cgroup_v2, "the cgroup's memory.max");
  consider(limits.cgroup_v1, "the cgroup's memory.limit_in_bytes");
  consider(limits.address_space, "the address-space limit RLIMIT_AS");
  return {lowest / 4 * 3, "3/4 of " + source + "; raise it with --max-memory"};
}

MemoryBudget default_memory_budget() { return default_memory_budget(read_memory_limits()); }

std::optional<std::uint64_t> parse_memory_size(const std::string& text) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p == text.data()) return std::nullopt;
  int shift = 0;
  if (p != end) {
    const char unit = *p++;
    if (p != end && (*p == 'i' || *p == 'B')) ++p;  // "Mi", "MB", "MiB" read as M
    if (p != end && *p == 'B') ++p;
    if (p != end) return std::nullopt;
    switch (unit) {
      case 'K':
      case 'k':
        shift = 10;
        break;
      case 'M':
      case 'm':
        shift = 20;
        break;
      case 'G':
      case 'g':
        shift = 30;
        break;
      case 'T':
      case 't':
        shift = 40;
        break;
      default:
        return std::nullopt;
    }
  }
  if (v > (UINT64_MAX >> shift)) return std::nullopt;
  return v << shift;
}

std::string format_bytes(std::uint64_t bytes) {
  char buf[32];
  const double b = double(bytes);
  if (bytes >= (std::uint64_t(1) << 30))
    std::snprintf(buf, sizeof buf, "%.1f GiB", b / double(1 << 30));
  else if (bytes >= (1u << 20))
    std::snprintf(buf, sizeof buf, "%.1f MiB", b / double(1 << 20));
  else
    std::snprintf(buf, sizeof buf, "%.0f KiB", b / 1024.0);
  return buf;
}

void require_within(const MemoryBudget& budget, std::uint64_t need, const std::string& file,
                    const std::string& what) {
  if (need <= budget.bytes) return;
  throw MemoryBudgetError(file, "",
                          what + " needs about " + format_bytes(need) + " (" +
                              std::to_string(need) + " bytes), over the memory budget of " +
                              format_bytes(budget.bytes) + " (" + budget.source + ")");
}

}  // namespace glint
