// core's 2-D Nelder-Mead (core/nelder_mead.h): the steps it documents, its stop, its count of
// evaluations, and convergence on a quadratic.
#include <doctest/doctest.h>

#include <cmath>

#include "glint/core/nelder_mead.h"

namespace glint {
namespace {

TEST_CASE("nelder_mead_2d: reflection, then expansion, step by step (f = -x)") {
  // Start (0,0) 0, (1,0) -1, (0,1) 0. Step 1: best (1,0), then (0,0) before (0,1) (a stable
  // order); (0,1) reflected through (0.5,0) to (1,-1), -1: not past the best, better than the
  // second: kept. Step 2: (1,0), (1,-1), (0,0); (0,0) reflected through (1,-0.5) to (2,-1),
  // -2, past the best: expanded to (3,-1.5), -3, kept. 3 + 1 + 2 evaluations.
  int calls = 0;
  const NelderMeadResult r = nelder_mead_2d(
      [&](double x, double) {
        ++calls;
        return -x;
      },
      0, 0, {.step = 1, .max_steps = 2, .tolerance = 0});
  CHECK(r.x == 3);
  CHECK(r.y == -1.5);
  CHECK(r.f == -3);
  CHECK(r.start == 0);
  CHECK(r.improved());
  CHECK(r.steps == 2);
  CHECK(r.evaluations == 6);
  CHECK(calls == 6);
}

TEST_CASE("nelder_mead_2d: stops once the values agree, keeps the start where nothing beats it") {
  const NelderMeadResult flat = nelder_mead_2d([](double, double) { return 2.0; }, 1, 1,
                                               {.step = 0.1, .max_steps = 40, .tolerance = 1e-7});
  CHECK(flat.steps == 0);
  CHECK(flat.evaluations == 3);
  CHECK_FALSE(flat.improved());
  CHECK(flat.x == 1);
  CHECK(flat.y == 1);
  // The minimum at the start: contractions and shrinks close in on it, nothing beats it.
  const NelderMeadResult bowl =
      nelder_mead_2d([](double x, double y) { return x * x + y * y; }, 0, 0,
                     {.step = 0.1, .max_steps = 40, .tolerance = 1e-6});
  CHECK_FALSE(bowl.improved());
  CHECK(bowl.x == 0);
  CHECK(bowl.y == 0);
  CHECK(bowl.steps < 40);
  CHECK(bowl.evaluations <= 3 + 3 * 40);
}

TEST_CASE("nelder_mead_2d: converges on a tilted, stretched quadratic, and max_steps bounds it") {
  auto f = [](double x, double y) {
    const double u = x - 1, v = y + 2;
    return u * u + 10 * v * v + 3 * u * v;  // positive definite, minimum 0 at (1, -2)
  };
  const NelderMeadResult r =
      nelder_mead_2d(f, 0, 0, {.step = 0.1, .max_steps = 400, .tolerance = 1e-16});
  CHECK(std::abs(r.x - 1) < 1e-5);
  CHECK(std::abs(r.y + 2) < 1e-5);
  CHECK(r.f < 1e-9);
  CHECK(r.steps < 400);
  const NelderMeadResult few =
      nelder_mead_2d(f, 0, 0, {.step = 0.1, .max_steps = 5, .tolerance = 0});
  CHECK(few.steps == 5);
  CHECK(few.evaluations <= 3 + 3 * 5);
  CHECK(few.f < few.start);
  CHECK(few.f > r.f);
  // NaN never wins: a refused half-plane is never left for.
  const NelderMeadResult half =
      nelder_mead_2d([&](double x, double y) { return y < -1 ? std::nan("") : f(x, y); }, 0, 0,
                     {.step = 0.1, .max_steps = 400, .tolerance = 1e-16});
  CHECK(half.y >= -1);
  CHECK(std::isfinite(half.f));
}

}  // namespace
}  // namespace glint
