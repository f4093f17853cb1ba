// glint/highlight/tracking.h -- matching projectors between two consecutive frames (the
// paper's future work, method.md §9): which highlight continued, appeared, vanished, split
// or merged. Used by `glint coherence`.
//
// Conventions
//  - Both frames' projectors are in the same object space (that of one mesh), so the match
//    is by the distance between maximum specular points in object space. The straight
//    distance stands in for the distance along the surface: at the gate's scale (a few
//    highlight sizes) the two differ by the surface's bending only.
//  - Only projectors of the same light are matched (HighlightProjector::light).
//  - Gate: a previous and a current projector may match when their points are at most
//    gate * max(half_right, half_up of either) apart: a highlight moves by less than its own
//    size between frames in a smooth animation.
//  - Nearest-neighbour in both directions: every current projector's parent is its nearest
//    previous one within the gate, every previous projector's child its nearest current one.
//    continued: mutual pairs; appeared: no parent; vanished: no child; split: a previous
//    projector that is the parent of two or more; merged: a current one that is the child of
//    two or more. Ties break to the lower index, so the result is deterministic.
//
// What it does not do: no smoothing over time, no identity over more than two frames (chain
// the calls), no geodesic distances.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "glint/highlight/projector_set.h"

namespace glint::highlight {

struct TrackingOptions {
  double gate = 2.0;  // > 0, in highlight half-sizes (see above)
};

struct TrackingResult {
  std::vector<int32_t> parent;  // #current: index into previous, -1 when none within the gate
  std::vector<int32_t> child;   // #previous: index into current, -1 when none
  std::vector<std::pair<int32_t, int32_t>> continued;  // (previous, current), mutual nearest
  std::vector<int32_t> appeared;  // current indices without a parent, increasing
  std::vector<int32_t> vanished;  // previous indices without a child, increasing
  std::vector<int32_t> split;     // previous indices that are the parent of >= 2 current
  std::vector<int32_t> merged;    // current indices that are the child of >= 2 previous
};

TrackingResult track_projectors(const std::vector<HighlightProjector>& previous,
                                const std::vector<HighlightProjector>& current,
                                const TrackingOptions& options = {});

// Principal directions are line fields, so a projector's (right, up) may come out turned by
// 180 degrees from one frame to the next (another seed triangle, another sign from the
// curvature estimate), flipping a directional texture. For every continued pair whose
// right vectors disagree (dot < 0) this turns the current projector's frame by 180 degrees
// about its axis (right, up -> -right, -up: still right-handed, same box).
void align_with_previous(const std::vector<HighlightProjector>& previous,
                         const TrackingResult& tracking, std::vector<HighlightProjector>* current);

}  // namespace glint::highlight
