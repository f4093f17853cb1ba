// glint/port/command_line.h -- the command line every port takes, and the one driver that runs
// it: a port supplies its device and its drawing (Port, Device, SceneRenderer); port_main
// does the rest, the same for every port: parsing (core/args.h), the scene, the checks
// before any work, the frame loop (port/frame_source.h), the outputs as one transaction and
// the dump (port/dump.h), the benchmark, the exit codes.
//
//   PORT SCENE (-o OUT.exr | --dump DIR) [--png OUT.png] [--size WxH] [--frame K | --frames A:B]
//        [--gpu] [--cpu-points]
//   PORT bench SCENE [--frames N] [--warmup N] [--size WxH] [--gpu] [--cpu-points]
//   PORT info [--gpu]
//
// What the candidate script (tests/port/render_candidate.sh) relies on: `PORT info` exits 0
// and prints the device on one line when the port can run here (else the port's tests skip,
// exit 77, with that line as the reason); `PORT scenes/NAME.json --dump C/NAME` writes the
// candidate folder C/NAME: image.exr, projectors.json, curvature.json (scenes with
// highlights), port.json, frame.json, mesh.ply. --gpu: a hardware device rather than the
// software one; --cpu-points: glint's point search instead of the port's own (when it has one).
// `bench` prints one JSON object: frame_ms (the median of the frames' CPU part, draw and
// read-back, each frame counted once), draw_ms, stages_ms, fps, as `glint bench` names them.
//
// Exit codes: 0 success; 1 no usable device, or a device error; 2 bad usage or input, or a
// scene feature the port lacks (Unsupported, named: never a silently different image).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/image/image.h"
#include "glint/port/frame_source.h"
#include "glint/port/limits.h"
#include "glint/render/render_frame.h"
#include "glint/scene/scene.h"

namespace glint::port {

// No device of the kind asked for can be opened here (exit 1).
struct DeviceUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DrawTimes {
  double draw_ms = 0;      // every pass of the frame, finished on the device
  double readback_ms = 0;  // the image back into host memory
};

// One scene drawn on a device: the frames of a FrameSource (which outlives the renderer), with
// the port's own point search if it has one.
class SceneRenderer {
 public:
  explicit SceneRenderer(const FrameSource& source) : source_(source) {}
  SceneRenderer(const SceneRenderer&) = delete;  // a renderer owns device objects
  SceneRenderer& operator=(const SceneRenderer&) = delete;
  virtual ~SceneRenderer() = default;
  // The port's own point search, or null for glint's (FrameSource::use_point_search).
  PointSearch* point_search() const { return points_.get(); }
  // The frame: channels R, G, B, A (linear, premultiplied), row 0 at the top, at
  // frame.inputs' width and height. `times` (may be null): render() and read_back() apart.
  image::Image draw(const Frame& frame, DrawTimes* times);

 protected:
  const scene::Scene& scene() const { return source_.scene(); }
  const render::PreparedScene& prepared() const { return source_.prepared(); }
  // Called by a renderer's constructor with its own search. The search outlives the
  // renderer's own members: it may read their buffers only while searching.
  void adopt_point_search(std::unique_ptr<PointSearch> search) { points_ = std::move(search); }

 private:
  // Every pass of the frame, finished on the device.
  virtual void render(const Frame& frame) = 0;
  // The frame render() drew, into `image` (allocated at its size, channels R, G, B, A).
  virtual void read_back(image::Image& image) = 0;

  const FrameSource& source_;
  std::unique_ptr<PointSearch> points_;
};

class Device {
 public:
  virtual ~Device() = default;
  virtual std::string description() const = 0;  // the renderer's name and version
  virtual std::unique_ptr<SceneRenderer> renderer(const FrameSource& source) = 0;
  // Called once every renderer is gone and before the run's outputs are committed: a device
  // whose errors surface only when it closes (a Vulkan validation layer reporting objects left
  // alive) closes here and throws, so that such a run writes nothing.
  virtual void finish() {}
};

struct Port {
  std::string program;  // "glint-gl": messages, help, port.json
  // Throws Unsupported naming the first scene feature the port lacks beyond those every port
  // lacks (`limits`); may be null. Run before any device work. cpu_points: the port's own
  // point search will not be used.
  void (*check_supported)(const scene::Scene& scene, bool cpu_points) = nullptr;
  // Opens the device: a hardware one with gpu, else the software default; throws
  // DeviceUnavailable.
  std::unique_ptr<Device> (*open)(bool gpu) = nullptr;
  // What its shaders hold (by default the kit's uniform block, port/frame_uniforms.h):
  // port_main refuses a scene beyond them, or beyond the ports' compute search, by name
  // before any device work (port/limits.h, check_limits).
  ShaderLimits limits = {};
};

int port_main(int argc, char** argv, const Port& port);

// The frames' times of `bench`: add() one frame each (its CPU part, draw and read-back);
// summary() the JSON keys frame_ms, draw_ms, stages_ms, fps (medians).
class BenchTimes {
 public:
  void add(double cpu_ms, const DrawTimes& draw);
  size_t frames() const { return total_.size(); }
  nlohmann::ordered_json summary() const;

 private:
  std::vector<double> total_, draw_, readback_, cpu_;
};

}  // namespace glint::port
