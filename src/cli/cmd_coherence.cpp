// glint coherence -- how smoothly highlights move across the frames of an animation
// (paper Fig. 8, docs/method.md §9): projectors are matched frame to frame, chained into tracks,
// and each track is measured in screen space.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/memory_budget.h"
#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/stopwatch.h"
#include "glint/highlight/tracking.h"
#include "glint/render/camera.h"
#include "glint/render/memory_estimate.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint::cli {
namespace {

const CommandSpec kSpec{
    "coherence",
    "SCENE --frames A:B [options]",
    "Track highlight projectors across frames: per track the trajectory smoothness (RMS second\n"
    "difference of the screen-space centre over the mean speed, pixels), the orientation change\n"
    "per frame (degrees, modulo 180), how much the drawn box jumps per frame (size change, centre\n"
    "and offset moves in half-sizes; steps where a traced box starts or stops drawing counted\n"
    "apart), and the frames where projectors appear, vanish, split or merge. JSON on stdout (or\n"
    "--json FILE).",
    1,
    1,
    {
        {"--frames", "A:B", "frames to analyse (required, at least 2)"},
        {"--threads", "N",
         "worker threads, fixed (default: one a core, and up to 2 more while other processes keep "
         "cores busy)"},
        {"--gate", "G", "match radius in eq. 8's highlight half-sizes, any footprint (default 2)"},
        {"--json", "FILE", "write the report here instead of stdout"},
        {"--max-memory", "BYTES",
         "refuse a run needing more (512M, 8G; default 3/4 of the machine's memory)"},
    }};

struct Sample {
  int frame;
  glm::dvec2 centre;               // pixels
  double angle_degrees;            // of the projector's up on screen, modulo 180 (drawn only)
  highlight::Projector projector;  // object space, for the box's jumps (footprint_step)
  size_t index;                    // in the frame's projectors (as --dump's projectors.json)
};

// {"median", "max"} of a measure over steps (0 and 0 for none).
nlohmann::ordered_json summary(const std::vector<double>& v) {
  return {{"median", median(v)}, {"max", v.empty() ? 0.0 : *std::max_element(v.begin(), v.end())}};
}

// The footprint_jump of a set of steps: how many, how many of them with both boxes drawn, how
// many start or stop drawing (footprint_step: a traced box may be the empty one), and the
// three measures' median and maximum over the steps with both drawn (undefined for the rest).
struct Jumps {
  std::vector<double> size, centre, offset;
  int64_t steps = 0, starts = 0, stops = 0, neither = 0;
  void add(const highlight::FootprintStep& j) {
    ++steps;
    switch (j.drawing) {
      case highlight::StepDrawing::kBoth:
        size.push_back(j.half_size_change);
        centre.push_back(j.centre_move);
        offset.push_back(j.offset_move);
        break;
      case highlight::StepDrawing::kStarts:
        ++starts;
        break;
      case highlight::StepDrawing::kStops:
        ++stops;
        break;
      case highlight::StepDrawing::kNeither:
        ++neither;
        break;
    }
  }
  void add(const Jumps& o) {
    steps += o.steps, starts += o.starts, stops += o.stops, neither += o.neither;
    size.insert(size.end(), o.size.begin(), o.size.end());
    centre.insert(centre.end(), o.centre.begin(), o.centre.end());
    offset.insert(offset.end(), o.offset.begin(), o.offset.end());
  }
  nlohmann::ordered_json json() const {
    return {{"steps", steps},
            {"drawn_steps", size.size()},
            {"starts_drawing", starts},
            {"stops_drawing", stops},
            {"draws_neither", neither},
            {"half_size_change", summary(size)},
            {"centre_move_half_sizes", summary(centre)},
            {"offset_move_half_sizes", summary(offset)}};
  }
};

double angle_difference_mod180(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 180.0);
  return d > 90.0 ? 180.0 - d : d;
}

int run(const Args& args) {
  if (!args.has("--frames")) throw UsageError("glint coherence: --frames A:B is required");
  auto [first, last] = parse_frame_range("--frames", *args.get("--frames"));
  if (last <= first) throw UsageError("glint coherence: --frames needs at least two frames");
  const scene::Scene scene =
      scene::load_scene(args.positional()[0],
                        json_limits(scene::scene_json_limits(), memory_budget(args, "coherence")));
  if (!scene.highlights)
    throw InputError(scene.path.string(), "/highlights", "missing: coherence tracks highlights");
  highlight::TrackingOptions tracking;
  if (auto g = args.get("--gate")) {
    try {
      tracking.gate = std::stod(*g);
    } catch (...) {
      tracking.gate = -1;
    }
    if (!(tracking.gate > 0)) throw UsageError("glint coherence: --gate must be a positive number");
  }
  // As `glint render`, a frame past the animation's last is a usage error.
  check_last_frame("glint coherence", "--frames", last, scene.animation.frames);
  ThreadPool pool(args.get_int("--threads", 0, 1, 256));
  warn_thread_shortfall(pool, "coherence");
  // Projectors only, no pass drawn: the geometry is the run's memory.
  require_within_budget(
      "coherence",
      estimate_render_memory(0, 0, 1, {}, pool.max_size(),
                             render::estimate_scene_memory(scene, pool.max_size())),
      memory_budget(args, "coherence"));
  const render::PreparedScene prepared = render::prepare_scene(scene, pool);
  render::FrameRenderer renderer(scene, prepared, pool);
  const int w = scene.image.width, h = scene.image.height;
  const render::CameraMatrices camera = render::camera_matrices(scene.camera, w, h);

  auto to_screen = [&](const glm::dmat4& world_from_obj, const glm::dvec3& p) {
    const glm::dvec4 c = camera.clip_from_world * world_from_obj * glm::dvec4(p, 1.0);
    return glm::dvec2((c.x / c.w * 0.5 + 0.5) * w, (0.5 - c.y / c.w * 0.5) * h);
  };

  std::map<int, std::vector<Sample>> tracks;  // track id -> samples
  std::vector<int> previous_ids;
  std::vector<highlight::HighlightProjector> previous;
  int next_id = 0;
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  std::vector<int> counts;
  render::FrameRequest request;
  request.draw = false;
  for (int frame = first; frame <= last; ++frame) {
    request.frame = frame;
    const std::vector<highlight::HighlightProjector> current = renderer.render(request).projectors;
    const glm::dmat4 wfo = render::world_from_object(scene.transform, scene.animation, frame);
    std::vector<int> ids(current.size(), -1);
    if (frame > first) {
      const highlight::TrackingResult t = highlight::track_projectors(previous, current, tracking);
      for (auto [p, c] : t.continued) ids[size_t(c)] = previous_ids[size_t(p)];
      auto list = [](const std::vector<int32_t>& v) { return nlohmann::json(v); };
      if (!t.appeared.empty() || !t.vanished.empty() || !t.split.empty() || !t.merged.empty())
        events.push_back({{"frame", frame},
                          {"appeared", list(t.appeared)},
                          {"vanished", list(t.vanished)},
                          {"split", list(t.split)},
                          {"merged", list(t.merged)}});
    }
    for (size_t i = 0; i < current.size(); ++i) {
      if (ids[i] < 0) ids[i] = next_id++;
      const highlight::Projector& pr = current[i].projector;
      const glm::dvec2 c = to_screen(wfo, pr.centre);
      // An empty box (nothing drawn) has no orientation on screen: its steps' rotation is
      // not counted (below).
      double a = 0;
      if (highlight::draws(pr)) {
        const glm::dvec2 u = to_screen(wfo, pr.centre + pr.half_up * pr.up) - c;
        a = std::atan2(-u.y, u.x) * 180.0 / M_PI;  // screen y is down
        a = std::fmod(a + 360.0, 180.0);
      }
      tracks[ids[i]].push_back({frame, c, a, pr, i});
    }
    counts.push_back(int(current.size()));
    previous = current;
    previous_ids = ids;
    std::cerr << "glint coherence: frame " << frame << " (" << frame - first + 1 << "/"
              << last - first + 1 << "): " << current.size() << " projectors\n";
  }

  nlohmann::ordered_json report;
  report["scene"] = scene.path.string();
  report["frames"] = {first, last};
  report["projectors_per_frame"] = counts;
  nlohmann::ordered_json per_track = nlohmann::ordered_json::array();
  double worst_rotation = 0;
  Jumps all;  // every continued step's jump
  for (const auto& [id, samples] : tracks) {
    nlohmann::ordered_json t;
    t["track"] = id;
    t["first_frame"] = samples.front().frame;
    t["last_frame"] = samples.back().frame;
    t["length"] = samples.size();
    nlohmann::ordered_json index = nlohmann::ordered_json::array();
    for (const Sample& s : samples) index.push_back(s.index);
    t["projector_index"] = index;  // frame first_frame + k: that frame's projector index[k]
    double speed = 0, second = 0, rot_max = 0, rot_sum = 0;
    int64_t rot_steps = 0;  // steps with both boxes drawn: the others have no orientation
    for (size_t k = 1; k < samples.size(); ++k) {
      speed += glm::length(samples[k].centre - samples[k - 1].centre);
      if (!highlight::draws(samples[k].projector) || !highlight::draws(samples[k - 1].projector))
        continue;
      const double r =
          angle_difference_mod180(samples[k].angle_degrees, samples[k - 1].angle_degrees);
      rot_max = std::max(rot_max, r);
      rot_sum += r;
      ++rot_steps;
    }
    for (size_t k = 2; k < samples.size(); ++k) {
      const glm::dvec2 d2 = samples[k].centre - 2.0 * samples[k - 1].centre + samples[k - 2].centre;
      second += glm::dot(d2, d2);
    }
    const size_t steps = samples.size() - 1;
    const double mean_speed = steps ? speed / double(steps) : 0.0;
    const double rms2 = samples.size() > 2 ? std::sqrt(second / double(samples.size() - 2)) : 0.0;
    t["mean_speed_px"] = mean_speed;
    t["rms_second_difference_px"] = rms2;
    t["smoothness"] = mean_speed > 0 ? rms2 / mean_speed : 0.0;  // 0 = perfectly uniform motion
    t["rotation_per_frame_deg"] = {{"mean", rot_steps ? rot_sum / double(rot_steps) : 0.0},
                                   {"max", rot_max}};
    worst_rotation = std::max(worst_rotation, rot_max);
    Jumps jumps;
    for (size_t k = 1; k < samples.size(); ++k)
      jumps.add(highlight::footprint_step(samples[k - 1].projector, samples[k].projector));
    t["footprint_jump"] = jumps.json();
    all.add(jumps);
    per_track.push_back(t);
  }
  report["tracks"] = per_track;
  report["events"] = events;
  report["max_rotation_per_frame_deg"] = worst_rotation;
  // Over every continued step of every track: how much the drawn box itself jumps, which the
  // tracker's gate (eq. 8's size for any footprint) does not see.
  report["footprint_jump"] = all.json();
  const std::string text = report.dump(2) + "\n";
  if (auto out = args.get("--json"))
    write_text_atomically(*out, text);
  else
    std::cout << text;
  return 0;
}

}  // namespace
const Command kCoherenceCommand{&kSpec, run};
}  // namespace glint::cli
