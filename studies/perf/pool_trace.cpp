// studies/perf/pool_trace.cpp -- how a frame's pool runs are handed out and where the
// participants wait (issue 27, goal 3: why two threads buy only 1.35x at 128 x 128). Renders
// FRAMES frames of SCENE after a warm-up, with the pool's probe on (glint/core/parallel.h,
// PoolTrace), and prints per run of a frame (the runs come in the same order every frame) the
// medians over frames of: the caller's serial work before it, the run's span (open to close), the
// worker's wake-up latency (open to its first look at the run) and how often it slept before it,
// the chunks each participant ran from its own block and stolen, the time each spent in chunks, the
// caller's wait at the end (its last chunk to the last chunk finished, then to the last worker
// out), and how often a chunk ran on another thread than in the frame before (the same thread frame
// after frame keeps its records in that core's cache). Then the frame's serial time (the caller
// outside any run), and each chunk's time in the short runs (the tiles, setup's groups). Every
// frame, then the frames in which both threads kept their cores (what an idle machine shows: on a
// loaded one, read those). Before them, the runs' wall time and tails a frame, as `glint bench
// --pool-timing` reports them (PoolTrace::times). A probe, not a benchmark: the probe's clock
// reads cost about 20 ns each.
// Built by CMake: build/tools/pool_trace.
//
// usage: pool_trace SCENE [WIDTH HEIGHT THREADS FRAMES]   (default the scene's size, 2, 2000;
// THREADS 0: the default pool, which adds standby workers while other processes keep cores busy)
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/render/render_frame.h"
#include "glint/render/scene_preparation.h"
#include "glint/scene/scene.h"

namespace {

using Kind = glint::PoolTrace::Kind;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
}

// One traced run, put together from every participant's events.
struct Run {
  int64_t chunks = 0;
  int64_t open = 0, all_done = 0, close = 0;
  std::vector<int64_t> join, leave;  // [participant], -1: never joined
  std::vector<int> own, stolen;      // [participant] chunks run
  std::vector<double> busy_ns;       // [participant] time in chunks
  std::vector<int> slept;            // [participant] the worker slept before joining
  std::vector<int> runner;           // [chunk] the participant that ran it
  std::vector<double> chunk_ns;      // [chunk] its time
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: pool_trace SCENE [WIDTH HEIGHT THREADS FRAMES]\n");
    return 2;
  }
  const glint::scene::Scene scene = glint::scene::load_scene(argv[1]);
  glint::render::FrameRequest request;
  request.width = argc > 2 ? std::atoi(argv[2]) : 0;
  request.height = argc > 3 ? std::atoi(argv[3]) : 0;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 2;
  const int frames = argc > 5 ? std::atoi(argv[5]) : 2000;
  if ((threads != 0 && threads < 2) || frames < 1 || request.width < 0 || request.height < 0) {
    std::fprintf(stderr, "pool_trace: THREADS 0 or at least 2, FRAMES at least 1\n");
    return 2;
  }
  glint::ThreadPool pool(threads);
  const glint::render::PreparedScene prepared = glint::render::prepare_scene(scene, pool);
  glint::render::FrameRenderer renderer(scene, prepared, pool);
  // Warm-up: half a second untraced (glint bench's reason: a CPU that has not been busy).
  const auto warm_until = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  while (std::chrono::steady_clock::now() < warm_until) renderer.render(request);

  glint::PoolTrace trace;
  trace.events.resize(size_t(pool.max_size()));
  for (auto& e : trace.events) e.reserve(size_t(frames) * 400);
  std::vector<std::pair<int64_t, int64_t>> frame_ns;  // start, end
  pool.set_trace(&trace);
  std::fprintf(stderr, "pool_trace: %d frames at %d threads...\n", frames, pool.size());
  for (int f = 0; f < frames; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    renderer.render(request);
    const auto t1 = std::chrono::steady_clock::now();
    auto ns = [](auto t) {
      return int64_t(
          std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count());
    };
    frame_ns.push_back({ns(t0), ns(t1)});
  }
  pool.set_trace(nullptr);

  // Runs by generation.
  const int P = pool.max_size();
  std::map<uint64_t, Run> runs;
  auto run_of = [&](uint64_t g) -> Run& {
    Run& r = runs[g];
    if (r.join.empty()) {
      r.join.assign(size_t(P), -1), r.leave.assign(size_t(P), -1);
      r.own.assign(size_t(P), 0), r.stolen.assign(size_t(P), 0);
      r.busy_ns.assign(size_t(P), 0), r.slept.assign(size_t(P), 0);
    }
    return r;
  };
  for (int p = 0; p < P; ++p) {
    int64_t chunk_start = 0;
    for (const glint::PoolTrace::Event& e : trace.events[size_t(p)]) {
      Run& r = run_of(e.run);
      switch (e.kind) {
        case Kind::kOpen:
          r.open = e.t_ns, r.chunks = e.chunk;
          r.runner.assign(size_t(e.chunk), -1);
          r.chunk_ns.assign(size_t(e.chunk), 0);
          break;
        case Kind::kJoin:
          r.join[size_t(p)] = e.t_ns, r.slept[size_t(p)] = int(e.chunk);
          break;
        case Kind::kOwn:
        case Kind::kStolen:
          (e.kind == Kind::kOwn ? r.own : r.stolen)[size_t(p)]++;
          chunk_start = e.t_ns;
          if (size_t(e.chunk) >= r.runner.size()) r.runner.resize(size_t(e.chunk) + 1, -1);
          r.runner[size_t(e.chunk)] = p;
          break;
        case Kind::kChunkDone:
          r.busy_ns[size_t(p)] += double(e.t_ns - chunk_start);
          if (size_t(e.chunk) < r.chunk_ns.size())
            r.chunk_ns[size_t(e.chunk)] = double(e.t_ns - chunk_start);
          break;
        case Kind::kLeave:
          r.leave[size_t(p)] = e.t_ns;
          break;
        case Kind::kAllDone:
          r.all_done = e.t_ns;
          break;
        case Kind::kClose:
          r.close = e.t_ns;
          break;
      }
    }
  }
  // Each frame's runs, in order.
  std::vector<std::vector<const Run*>> per_frame(static_cast<size_t>(frames));
  {
    auto it = runs.begin();
    for (int f = 0; f < frames; ++f) {
      while (it != runs.end() && it->second.open < frame_ns[size_t(f)].first) ++it;
      while (it != runs.end() && it->second.open <= frame_ns[size_t(f)].second)
        per_frame[size_t(f)].push_back(&(it++)->second);
    }
  }
  const size_t R = per_frame[0].size();
  int same = 0;
  for (const auto& fr : per_frame) same += fr.size() == R;
  std::printf(
      "pool_trace %s %dx%d, %d threads, %d frames: %zu pooled runs a frame (%d of %d frames "
      "alike)\n\n",
      argv[1], request.width, request.height, pool.size(), frames, R, same, frames);
  // Every frame, then only those in which the worker joined every run within 20 us of its
  // opening and both ran chunks of each (both kept a core throughout: what an idle machine
  // shows).
  auto table = [&](const std::vector<bool>& keep) {
    std::printf(
        "| run | chunks | participants | caller alone before it us | span us | tail us | worker "
        "joined | its join us "
        "(median, p90) | worker slept | "
        "caller own+stolen "
        "| worker own+stolen | caller busy us | worker busy us | caller waits at end us | then "
        "for the worker to leave us | chunks moved from the frame before |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    std::vector<double> frame_us, serial_us, runs_us;
    for (size_t k = 0; k < R; ++k) {
      std::vector<double> parts, tail, before, span, join, joined, slept, co, cs, wo, ws, cb, wb,
          wait_end, wait_close, moved;
      const Run* prev = nullptr;
      for (size_t f = 0; f < per_frame.size(); ++f) {
        const auto& fr = per_frame[f];
        if (fr.size() != R || !keep[f]) {
          prev = nullptr;
          continue;
        }
        const Run& r = *fr[k];
        span.push_back(double(r.close - r.open) / 1e3);
        // Its tail (PoolTrace::times): the first participant out of chunks to every chunk done.
        int64_t first_leave = r.leave[0];
        int joined_n = 0;
        for (int p = 0; p < P; ++p) {
          joined_n += r.join[size_t(p)] >= 0;
          if (r.leave[size_t(p)] >= 0 && r.leave[size_t(p)] < first_leave)
            first_leave = r.leave[size_t(p)];
        }
        parts.push_back(joined_n);
        tail.push_back(double(r.all_done - first_leave) / 1e3);
        // The caller's serial work before the run: since the frame began or the last run closed.
        before.push_back(double(r.open - (k == 0 ? frame_ns[f].first : fr[k - 1]->close)) / 1e3);
        double first_join = -1;
        for (int p = 1; p < P; ++p)
          if (r.join[size_t(p)] >= 0 && (first_join < 0 || r.join[size_t(p)] < first_join))
            first_join = double(r.join[size_t(p)]);
        joined.push_back(first_join >= 0);
        if (first_join >= 0) join.push_back((first_join - double(r.open)) / 1e3);
        slept.push_back(r.slept[1]);
        co.push_back(r.own[0]), cs.push_back(r.stolen[0]);
        double wo_sum = 0, ws_sum = 0, wb_sum = 0;
        for (int p = 1; p < P; ++p)
          wo_sum += r.own[size_t(p)], ws_sum += r.stolen[size_t(p)], wb_sum += r.busy_ns[size_t(p)];
        wo.push_back(wo_sum), ws.push_back(ws_sum);
        cb.push_back(r.busy_ns[0] / 1e3), wb.push_back(wb_sum / 1e3);
        wait_end.push_back(double(r.all_done - r.leave[0]) / 1e3);
        wait_close.push_back(double(r.close - r.all_done) / 1e3);
        if (prev && prev->runner.size() == r.runner.size()) {
          int m = 0;
          for (size_t c = 0; c < r.runner.size(); ++c) m += r.runner[c] != prev->runner[c];
          moved.push_back(m);
        }
        prev = &r;
      }
      std::printf(
          "| %zu | %lld | %.2f | %.2f | %.2f | %.2f | %.0f %% | %.2f, %.2f | %.0f %% | %.1f+%.1f | "
          "%.1f+%.1f | "
          "%.2f | "
          "%.2f | %.2f "
          "| %.2f | %.2f of %lld |\n",
          k + 1, (long long)per_frame[0][k]->chunks, mean(parts), median(before), median(span),
          median(tail), 100 * mean(joined), median(join), quantile(join, 0.9), 100 * mean(slept),
          median(co), median(cs), median(wo), median(ws), median(cb), median(wb), median(wait_end),
          median(wait_close), mean(moved), (long long)per_frame[0][k]->chunks);
    }
    for (int f = 0; f < frames; ++f) {
      const auto& fr = per_frame[size_t(f)];
      if (!keep[size_t(f)]) continue;
      const double frame = double(frame_ns[size_t(f)].second - frame_ns[size_t(f)].first) / 1e3;
      double in_runs = 0;
      for (const Run* r : fr) in_runs += double(r->close - r->open) / 1e3;
      frame_us.push_back(frame), runs_us.push_back(in_runs), serial_us.push_back(frame - in_runs);
    }
    std::printf(
        "\n%d frames; a frame (median, p10-p90): %.2f us (%.2f-%.2f), in pooled runs %.2f us, the "
        "caller "
        "alone outside them %.2f us (inline one-chunk runs and serial stages).\n\n",
        int(frame_us.size()), median(frame_us), quantile(frame_us, 0.1), quantile(frame_us, 0.9),
        median(runs_us), median(serial_us));
  };
  std::vector<bool> all(per_frame.size(), true), kept(per_frame.size(), true);
  for (size_t f = 0; f < per_frame.size(); ++f)
    for (const Run* r : per_frame[f]) {
      // The worker in within 20 us and both at work: each ran a chunk (a caller preempted
      // when it woke the worker runs none).
      bool on_time = false;
      for (int p = 1; p < P; ++p)
        on_time |= r->join[size_t(p)] >= 0 && r->join[size_t(p)] - r->open < 20000 &&
                   r->own[size_t(p)] + r->stolen[size_t(p)] > 0;
      if (!on_time || r->own[0] + r->stolen[0] == 0) kept[f] = false;
    }
  // The figures `glint bench --pool-timing` reports, from the same probe's events.
  const glint::PoolTrace::Times times = trace.times();
  std::printf(
      "The pooled runs' wall time a frame %.4f ms, their tails %.4f ms (PoolTrace::times: glint "
      "bench --pool-timing's pool_wall_ms and pool_tail_ms), %lld runs.\n\n",
      times.wall_ns / 1e6 / frames, times.tail_ns / 1e6 / frames, (long long)times.runs);
  std::printf("Every frame:\n\n");
  table(all);
  std::printf(
      "The frames whose every run the worker joined within 20 us, both running chunks:\n\n");
  table(kept);
  // Each chunk's time in the runs of at most 20 chunks (a tile run's tiles, setup's groups), over
  // every frame: how even a run's work is, and so how well it can split.
  for (size_t k = 0; k < R; ++k) {
    const int64_t chunks = per_frame[0][k]->chunks;
    if (chunks > 20) continue;
    std::printf("\nRun %zu, each chunk's us (median over the frames):", k + 1);
    for (int64_t c = 0; c < chunks; ++c) {
      std::vector<double> t;
      for (const auto& fr : per_frame)
        if (fr.size() == R && size_t(c) < fr[k]->chunk_ns.size())
          t.push_back(fr[k]->chunk_ns[size_t(c)] / 1e3);
      std::printf(" %.2f", median(t));
    }
    std::printf("\n");
  }
  return 0;
}
