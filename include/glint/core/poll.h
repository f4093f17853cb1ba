// glint/core/poll.h -- a bounded busy wait that gives its core up when the machine is shared.
//
// Conventions
//  - Time from a steady clock (`now`, std::chrono::steady_clock::now in the pool; a test passes
//    its own). Durations in microseconds.
//  - Timing only: what a wait returns never reaches a result (determinism).
#pragma once

#include <chrono>

namespace glint {

// A gap this long between two of a poll's clock readings (64 pauses apart, about 2 us on an
// idle core) means the poller was descheduled: another process wants this core.
inline constexpr std::chrono::microseconds kDescheduled(50);

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Polls done() until it holds, `limit` has passed, or the poller finds it was descheduled;
// returns done(). A false return tells the caller to sleep: a poller that lost its core once
// would otherwise take it back from a thread the kernel could run there (on a shared machine,
// the pool's participant that still holds a chunk).
template <class Done, class Now>
bool poll_for(std::chrono::microseconds limit, Done done, Now now) {
  if (limit.count() == 0) return done();
  auto last = now();
  const auto deadline = last + limit;
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (done()) return true;
      cpu_relax();
    }
    const auto t = now();
    if (t >= deadline || t - last > kDescheduled) return done();
    last = t;
  }
}

template <class Done>
bool poll_for(std::chrono::microseconds limit, Done done) {
  return poll_for(limit, done, [] { return std::chrono::steady_clock::now(); });
}

}  // namespace glint
