// Projector matching between consecutive frames (method.md §9).
#include "glint/highlight/tracking.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace glint::highlight {

namespace {

// Eq. 8's size, not the drawn box's: the gate's unit is the point's, for every footprint.
double size_of(const HighlightProjector& p) { return p.tracking_size; }

// Index of the nearest of `to` within the gate (same light), -1 when none; ties to the lower.
int32_t nearest(const HighlightProjector& from, const std::vector<HighlightProjector>& to,
                double gate) {
  int32_t best = -1;
  double best_d = 0;
  for (size_t j = 0; j < to.size(); ++j) {
    if (to[j].light != from.light) continue;
    const double d = glm::distance(from.point.position, to[j].point.position);
    if (d > gate * std::max(size_of(from), size_of(to[j]))) continue;
    if (best < 0 || d < best_d) {
      best = static_cast<int32_t>(j);
      best_d = d;
    }
  }
  return best;
}

}  // namespace

TrackingResult track_projectors(const std::vector<HighlightProjector>& previous,
                                const std::vector<HighlightProjector>& current,
                                const TrackingOptions& options) {
  TrackingResult r;
  r.parent.resize(current.size());
  r.child.resize(previous.size());
  for (size_t i = 0; i < current.size(); ++i)
    r.parent[i] = nearest(current[i], previous, options.gate);
  for (size_t i = 0; i < previous.size(); ++i)
    r.child[i] = nearest(previous[i], current, options.gate);
  std::vector<int32_t> children(previous.size(), 0), parents(current.size(), 0);
  for (size_t i = 0; i < current.size(); ++i) {
    if (r.parent[i] < 0) {
      r.appeared.push_back(static_cast<int32_t>(i));
    } else {
      ++children[r.parent[i]];
      if (r.child[r.parent[i]] == static_cast<int32_t>(i))
        r.continued.emplace_back(r.parent[i], static_cast<int32_t>(i));
    }
  }
  for (size_t i = 0; i < previous.size(); ++i) {
    if (r.child[i] < 0)
      r.vanished.push_back(static_cast<int32_t>(i));
    else
      ++parents[r.child[i]];
    if (children[i] >= 2) r.split.push_back(static_cast<int32_t>(i));
  }
  for (size_t i = 0; i < current.size(); ++i)
    if (parents[i] >= 2) r.merged.push_back(static_cast<int32_t>(i));
  std::sort(r.continued.begin(), r.continued.end());
  return r;
}

FootprintStep footprint_step(const Projector& previous, const Projector& current) {
  auto change = [](double a, double b) { return std::max(a, b) / std::min(a, b) - 1.0; };
  auto in_half_sizes = [&](const glm::dvec3& d) {
    return std::hypot(glm::dot(d, previous.right) / previous.half_right,
                      glm::dot(d, previous.up) / previous.half_up);
  };
  FootprintStep s;
  const bool was = draws(previous), is = draws(current);
  if (!was || !is) {
    s.drawing = was ? StepDrawing::kStops : is ? StepDrawing::kStarts : StepDrawing::kNeither;
    return s;
  }
  s.half_size_change = std::max(change(previous.half_right, current.half_right),
                                change(previous.half_up, current.half_up));
  s.centre_move = in_half_sizes(current.centre - previous.centre);
  s.offset_move =
      in_half_sizes((current.centre - current.point) - (previous.centre - previous.point));
  return s;
}

void align_with_previous(const std::vector<HighlightProjector>& previous,
                         const TrackingResult& tracking, std::vector<HighlightProjector>* current) {
  for (const auto& [p, c] : tracking.continued) {
    Projector& cur = (*current)[c].projector;
    if (glm::dot(cur.right, previous[p].projector.right) < 0) {
      cur.right = -cur.right;
      cur.up = -cur.up;
    }
  }
}

}  // namespace glint::highlight
