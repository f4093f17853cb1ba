// The exact-ball pieces: clipped segment lengths and triangle areas inside a sphere.
#include <cmath>

#include <doctest/doctest.h>

#include "../../src/curvature/ball_geometry.h"

namespace glint {

TEST_CASE("exact ball: segment and triangle clipping against known values") {
  using curvature::detail::segment_length_in_ball;
  using curvature::detail::triangle_area_in_ball;
  using curvature::detail::triangle_meets_ball;
  const glm::dvec3 o(0);
  CHECK(segment_length_in_ball({-2, 0, 0}, {2, 0, 0}, o, 1) == doctest::Approx(2));
  CHECK(segment_length_in_ball({0, 0, 0}, {2, 0, 0}, o, 1) == doctest::Approx(1));
  CHECK(segment_length_in_ball({-2, 2, 0}, {2, 2, 0}, o, 1) == 0);
  CHECK(segment_length_in_ball({0.1, 0, 0}, {0.2, 0, 0}, o, 1) == doctest::Approx(0.1));
  // A triangle wholly inside: its area.
  CHECK(triangle_area_in_ball({0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}, o, 1) == doctest::Approx(0.125));
  // A big triangle around the ball's centre: the whole disk pi r^2, and at height h the disk
  // of radius sqrt(r^2 - h^2).
  CHECK(triangle_area_in_ball({-10, -10, 0}, {10, -10, 0}, {0, 10, 0}, o, 1) ==
        doctest::Approx(M_PI));
  CHECK(triangle_area_in_ball({-10, -10, 0.6}, {10, -10, 0.6}, {0, 10, 0.6}, o, 1) ==
        doctest::Approx(M_PI * 0.64));
  // A quarter disk: the corner of a big right triangle at the centre.
  CHECK(triangle_area_in_ball({0, 0, 0}, {10, 0, 0}, {0, 10, 0}, o, 1) ==
        doctest::Approx(M_PI / 4));
  // Far away: exactly zero, and no contact (not a rounding residue).
  CHECK(triangle_area_in_ball({5, 5, 0}, {6, 5, 0}, {5, 6, 0}, o, 1) == 0);
  CHECK_FALSE(triangle_meets_ball({5, 5, 0}, {6, 5, 0}, {5, 6, 0}, o, 1));
  CHECK(triangle_meets_ball({-10, -10, 0.5}, {10, -10, 0.5}, {0, 10, 0.5}, o, 1));
}

}  // namespace glint
