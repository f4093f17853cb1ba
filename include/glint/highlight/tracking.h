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
//    gate * the larger tracking_size of the two apart (HighlightProjector::tracking_size: eq.
//    8's larger half-size at the point, with the scale controls): a highlight moves by less
//    than its own size between frames in a smooth animation. The gate measures how far a
//    maximum point may move and still be the same highlight, a property of the point (its
//    curvature scale), not of the box drawn around it: so it is eq. 8's size whatever the
//    footprint ("paper" or "traced"), and two footprints' events are counted on one ruler.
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

// How much a continued projector's drawn box jumps between two frames, in its own units: the
// tracker's gate is eq. 8's size (above), so this is what tells footprints apart.
//   half_size_change: the larger of the two half-sizes' changes, each the larger over the
//     smaller minus 1 (0: the same size; growing and shrinking by a factor count alike).
//   centre_move: |c' - c| in the previous box's half-sizes, along its right and up:
//     sqrt((d.right / half_right)^2 + (d.up / half_up)^2), d = c' - c (1: to its rim).
//   offset_move: the same for the centre's move relative to the maximum point, d = (c' - p')
//     - (c - p): what the footprint adds to the point's own motion (0 for eq. 8's centred
//     box without the translation control).
// Right and up may be turned by 180 degrees between the two (align_with_previous): the
// measures do not see it. Where either box is the empty one (draws() false: a traced
// footprint whose rays found no region, highlight/projector.h) the step is counted by
// `drawing` instead (it starts or stops drawing, or neither frame draws) and the three
// measures are undefined, left 0: not a size change of infinity, which would say a drawn box
// jumped.
enum class StepDrawing : uint8_t { kBoth, kStarts, kStops, kNeither };
struct FootprintStep {
  StepDrawing drawing = StepDrawing::kBoth;
  double half_size_change = 0, centre_move = 0, offset_move = 0;  // kBoth only
};
FootprintStep footprint_step(const Projector& previous, const Projector& current);

// Principal directions are line fields, so a projector's (right, up) may come out turned by
// 180 degrees from one frame to the next (another seed triangle, another sign from the
// curvature estimate), flipping a directional texture. For every continued pair whose
// right vectors disagree (dot < 0) this turns the current projector's frame by 180 degrees
// about its axis (right, up -> -right, -up: still right-handed, same box).
void align_with_previous(const std::vector<HighlightProjector>& previous,
                         const TrackingResult& tracking, std::vector<HighlightProjector>* current);

}  // namespace glint::highlight
