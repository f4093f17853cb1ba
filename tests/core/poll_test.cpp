// poll_for: a bounded busy wait that stops early when its clock readings show it lost its
// core (a gap above kDescheduled), and otherwise polls until done() holds or the limit.
#include <doctest/doctest.h>

#include <chrono>
#include <functional>
#include <vector>

#include "glint/core/poll.h"

using std::chrono::microseconds;
using Time = std::chrono::steady_clock::time_point;

namespace {

// A clock that advances by the given steps, one per reading (then by 1 us a reading).
struct ScriptedClock {
  std::vector<microseconds> steps;
  size_t readings = 0;
  Time t{};
  Time operator()() {
    t += readings < steps.size() ? steps[readings] : microseconds(1);
    ++readings;
    return t;
  }
};

}  // namespace

TEST_CASE("poll_for: polls to its limit on a clock without gaps, stops at a descheduling gap") {
  // 1 us between readings: 100 readings to a 100 us limit.
  ScriptedClock steady{{microseconds(0)}};
  int calls = 0;
  CHECK_FALSE(glint::poll_for(
      microseconds(100), [&] { return ++calls < 0; }, std::ref(steady)));
  CHECK(steady.readings == 101);

  // Gaps of 40 us (below kDescheduled) do not stop it either: 100 us in three of them.
  ScriptedClock slow{{microseconds(0), microseconds(40), microseconds(40), microseconds(40)}};
  CHECK_FALSE(glint::poll_for(
      microseconds(100), [] { return false; }, std::ref(slow)));
  CHECK(slow.readings == 4);

  // A 60 us gap at the third reading: the poll ends there, long before its 1000 us limit.
  ScriptedClock preempted{{microseconds(0), microseconds(1), microseconds(60)}};
  CHECK_FALSE(glint::poll_for(
      microseconds(1000), [] { return false; }, std::ref(preempted)));
  CHECK(preempted.readings == 3);

  // done() ends it at once, and a zero limit asks done() once without reading the clock.
  ScriptedClock unused{{}};
  int asked = 0;
  CHECK(glint::poll_for(
      microseconds(1000), [&] { return ++asked == 5; }, std::ref(unused)));
  CHECK(asked == 5);
  asked = 0;
  ScriptedClock never{{}};
  CHECK_FALSE(glint::poll_for(
      microseconds(0), [&] { return ++asked > 1; }, std::ref(never)));
  CHECK(asked == 1);
  CHECK(never.readings == 0);
}
