// FunctionRef: calls the caller's callable itself (no copy), with arguments and result.
#include <doctest/doctest.h>

#include <string>

#include "glint/core/function_ref.h"

using glint::FunctionRef;

namespace {
int apply(FunctionRef<int(int, const std::string&)> f, int x) { return f(x, "ab"); }
}  // namespace

TEST_CASE("FunctionRef calls the callable it refers to, not a copy of it") {
  int calls = 0;
  auto counted = [&calls](int x, const std::string& s) {
    ++calls;
    return x * 10 + int(s.size());
  };
  CHECK(apply(counted, 4) == 42);
  CHECK(apply(counted, 1) == 12);
  CHECK(calls == 2);

  // A stateful callable: its state changes in place, so a copy would lose it.
  struct Accumulate {
    int total = 0;
    void operator()(int x) { total += x; }
  } acc;
  const FunctionRef<void(int)> add = acc;
  add(3);
  add(4);
  CHECK(acc.total == 7);

  CHECK(bool(add));
  CHECK_FALSE(bool(FunctionRef<void(int)>()));
}
