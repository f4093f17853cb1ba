// A deterministic 2-D Nelder-Mead (core/nelder_mead.h).
#include "glint/core/nelder_mead.h"

#include <array>
#include <cstddef>
#include <utility>

namespace glint {

NelderMeadResult nelder_mead_2d(FunctionRef<double(double, double)> f, double x0, double y0,
                                const NelderMeadOptions& options) {
  struct Vertex {
    double x, y, f;
  };
  NelderMeadResult out;
  auto at = [&](double x, double y) {
    ++out.evaluations;
    return Vertex{x, y, f(x, y)};
  };
  std::array<Vertex, 3> v = {at(x0, y0), at(x0 + options.step, y0), at(x0, y0 + options.step)};
  out.start = v[0].f;
  for (; out.steps < options.max_steps; ++out.steps) {
    // Best first, worst last; a stable order (ties keep their places).
    if (v[1].f < v[0].f) std::swap(v[0], v[1]);
    if (v[2].f < v[1].f) std::swap(v[1], v[2]);
    if (v[1].f < v[0].f) std::swap(v[0], v[1]);
    if (v[2].f - v[0].f <= options.tolerance) break;
    const double mx = 0.5 * (v[0].x + v[1].x), my = 0.5 * (v[0].y + v[1].y);
    const Vertex reflected = at(2 * mx - v[2].x, 2 * my - v[2].y);
    if (reflected.f < v[0].f) {  // past the best: try twice as far
      const Vertex expanded = at(3 * mx - 2 * v[2].x, 3 * my - 2 * v[2].y);
      v[2] = expanded.f < reflected.f ? expanded : reflected;
    } else if (reflected.f < v[1].f) {
      v[2] = reflected;
    } else {  // contract towards the mean, else shrink towards the best
      const Vertex contracted = at(0.5 * (mx + v[2].x), 0.5 * (my + v[2].y));
      if (contracted.f < v[2].f) {
        v[2] = contracted;
      } else {
        v[1] = at(0.5 * (v[0].x + v[1].x), 0.5 * (v[0].y + v[1].y));
        v[2] = at(0.5 * (v[0].x + v[2].x), 0.5 * (v[0].y + v[2].y));
      }
    }
  }
  size_t best = 0;
  for (size_t i = 1; i < 3; ++i)
    if (v[i].f < v[best].f) best = i;
  out.x = v[best].x;
  out.y = v[best].y;
  out.f = v[best].f;
  return out;
}

}  // namespace glint
