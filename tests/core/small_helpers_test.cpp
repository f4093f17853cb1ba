// The small helpers every module shares: union-find, finite checks, scratch pool, number
// formatting, stopwatch and median.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "glint/core/finite.h"
#include "glint/core/format_number.h"
#include "glint/core/scratch_pool.h"
#include "glint/core/stopwatch.h"
#include "glint/core/union_find.h"

namespace glint {
namespace {

TEST_CASE("UnionFind: a set's representative is its smallest index, whatever the union order") {
  UnionFind a(6), b(6);
  // The same partition {0, 2, 5}, {1, 4}, {3} built in two different orders.
  CHECK(a.unite(5, 2));
  CHECK(a.unite(2, 0));
  CHECK(a.unite(4, 1));
  CHECK_FALSE(a.unite(0, 5));  // already one set
  CHECK(b.unite(0, 5));
  CHECK(b.unite(1, 4));
  CHECK(b.unite(5, 2));
  for (size_t i = 0; i < 6; ++i) CHECK(a.find(i) == b.find(i));
  CHECK(a.find(5) == 0);
  CHECK(a.find(2) == 0);
  CHECK(a.find(4) == 1);
  CHECK(a.find(3) == 3);
  CHECK(a.size() == 6);
}

TEST_CASE("all_finite: false for NaN and infinities in any component") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(all_finite(glm::dvec3(0, -1e308, 1e-320)));
  CHECK_FALSE(all_finite(glm::dvec3(0, 0, nan)));
  CHECK_FALSE(all_finite(glm::dvec3(-inf, 0, 0)));
  CHECK_FALSE(all_finite(glm::dvec3(0, inf, 0)));
  CHECK(all_finite(glm::vec4(1, 2, 3, 4)));
  CHECK_FALSE(all_finite(glm::vec4(1, 2, 3, std::nanf(""))));
}

TEST_CASE("ScratchPool: an object given back is taken again, made only when none is free") {
  ScratchPool<int> pool;
  int made = 0;
  auto make = [&] {
    ++made;
    return std::make_unique<int>(made);
  };
  std::unique_ptr<int> first = pool.take(make);
  std::unique_ptr<int> second = pool.take(make);
  CHECK(made == 2);
  int* const address = first.get();
  pool.give_back(std::move(first));
  CHECK(pool.free_count() == 1);
  std::unique_ptr<int> again = pool.take(make);
  CHECK(made == 2);
  CHECK(again.get() == address);
  CHECK(pool.free_count() == 0);
  pool.give_back(std::move(again));
  pool.give_back(std::move(second));
  CHECK(pool.free_count() == 2);
}

TEST_CASE("format_number: significant digits as std::ostream writes them") {
  CHECK(format_number(0.125, 9) == "0.125");
  CHECK(format_number(1.0 / 3.0, 4) == "0.3333");
  CHECK(format_number(12345.678, 6) == "12345.7");
  CHECK(format_number(1e-7, 9) == "1e-07");
  CHECK(format_number(std::numeric_limits<double>::infinity(), 4) == "inf");
  CHECK(format_number(-std::numeric_limits<double>::infinity(), 4) == "-inf");
}

TEST_CASE("Stopwatch: time since start, never negative, restart goes back to zero") {
  Stopwatch watch;
  const double a = watch.ms();
  const double b = watch.ms();
  CHECK(a >= 0);
  CHECK(b >= a);
  CHECK(watch.seconds() * 1000 >= b);
  watch.restart();
  CHECK(watch.ms() >= 0);
  CHECK(ms_since(Stopwatch::Clock::now()) >= 0);
}

TEST_CASE("median: the middle timing, or the mean of the middle two, in any order, 0 for none") {
  CHECK(median({}) == 0.0);
  CHECK(median({4.0}) == 4.0);
  CHECK(median({9.0, 1.0, 5.0}) == 5.0);
  CHECK(median({8.0, 2.0, 6.0, 4.0}) == 5.0);
}

}  // namespace
}  // namespace glint
