// glint/core/nelder_mead.h -- a deterministic Nelder-Mead minimiser in two unknowns, for the
// traced footprint's polish (highlight/traced_footprint.h, step 4) and the port kit's
// independent re-derivation of it (port/projector.cpp): the search is written once, each
// objective where its method lives.
//
// Conventions
//  - The simplex starts at (x0, y0), (x0 + step, y0), (x0, y0 + step). Each step orders the
//    vertices best first by a stable sort (ties keep their places), stops once the worst
//    value is within `tolerance` of the best, then reflects the worst vertex through the
//    mean of the other two; a reflection better than the best is tried twice as far (the
//    better of the two is kept); one better than the second is kept; else the worst is
//    contracted halfway towards that mean and, if that is no better than the worst, the
//    simplex shrinks halfway towards the best. The coefficients (1, 2, 1/2, 1/2) are the
//    standard ones; every point is computed in that order of operations, so that two
//    callers with bit-identical objectives land on bit-identical results.
//  - At most `max_steps` steps, each costing 1, 2 or 3 evaluations (or 2 for a shrink), plus
//    the 3 of the start: at most 3 + 3 max_steps.
//  - The objective may return any value (a large one to refuse a point); a NaN compares false
//    and so never wins. No allocation, no state between calls.
#pragma once

#include "glint/core/function_ref.h"

namespace glint {

struct NelderMeadOptions {
  double step = 0;       // the start simplex's edge, along each unknown
  int max_steps = 0;     // steps at most (the start's 3 evaluations not counted)
  double tolerance = 0;  // stop once the simplex's values agree to this
};

struct NelderMeadResult {
  double x = 0, y = 0, f = 0;  // the best vertex at the stop (the first best, in order)
  double start = 0;            // the objective at (x0, y0)
  int steps = 0, evaluations = 0;
  bool improved() const { return f < start; }  // false: keep the start
};

// Minimises f(x, y) from (x0, y0) (see above).
NelderMeadResult nelder_mead_2d(FunctionRef<double(double, double)> f, double x0, double y0,
                                const NelderMeadOptions& options);

}  // namespace glint
