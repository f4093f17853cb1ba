// port::port_main, the command line and driver every port shares, run with a fake port (a
// device that draws a flat image, no GPU needed): the outputs, port.json's word on each
// stage, the exit codes, all outputs or none; and the benchmark's frame times.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glint/port/command_line.h"

using namespace glint;
namespace fs = std::filesystem;

namespace {

float g_value = 0.25f;        // what the fake device draws (NaN: a broken port)
bool g_available = true;      // whether its device opens
int g_searches = 0;           // calls of its point search
bool g_finish_fails = false;  // whether its device reports an error when it closes
int g_renderers = 0;          // renderers alive
int g_finished = 0;           // finish() calls, each with no renderer alive

class NoPoints final : public port::PointSearch {
 public:
  void find_candidates(const highlight::ObjectLight&, const highlight::ObjectEye&,
                       const highlight::SpecularPointOptions&,
                       std::vector<highlight::PointCandidate>&) override {
    ++g_searches;
  }
};

class FlatRenderer final : public port::SceneRenderer {
 public:
  explicit FlatRenderer(const port::FrameSource& source) : SceneRenderer(source) {
    adopt_point_search(std::make_unique<NoPoints>());
    ++g_renderers;
  }
  ~FlatRenderer() override { --g_renderers; }

 private:
  void render(const port::Frame&) override {}
  void read_back(image::Image& image) override {
    for (float& v : image.pixels) v = g_value;
  }
};

class FlatDevice final : public port::Device {
 public:
  std::string description() const override { return "flat device 1.0"; }
  std::unique_ptr<port::SceneRenderer> renderer(const port::FrameSource& source) override {
    return std::make_unique<FlatRenderer>(source);
  }
  // As a Vulkan device under its validation layer: what it says on closing fails the run.
  void finish() override {
    if (g_renderers == 0) ++g_finished;
    if (g_finish_fails) throw std::runtime_error("flat device: an object left alive");
  }
};

void check_supported(const scene::Scene& scene, bool) {
  if (scene.image.samples > 1) throw port::Unsupported(scene.path.string() + ": no supersampling");
}

std::unique_ptr<port::Device> open(bool gpu) {
  if (gpu || !g_available) throw port::DeviceUnavailable("no flat device here");
  return std::make_unique<FlatDevice>();
}

int run(std::vector<std::string> args, port::ShaderLimits limits = {}) {
  args.insert(args.begin(), "glint-flat");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return port::port_main(int(argv.size()), argv.data(),
                         {"glint-flat", &check_supported, &open, limits});
}

const fs::path kScratch = fs::path(GLINT_BINARY_DIR) / "test-scratch" / "port-kit";
const std::string kScene = std::string(GLINT_SOURCE_DIR) + "/scenes/fig6_sphere_circle.json";

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("port command line: --dump writes the candidate folder and says who made each stage") {
  const fs::path kDir = kScratch / "dump";  // one folder per test: ctest runs them at once
  fs::remove_all(kDir);
  g_value = 0.25f, g_available = true, g_searches = 0;
  REQUIRE(run({kScene, "--size", "32x32", "--dump", (kDir / "own").string()}) == 0);
  for (const char* f :
       {"image.exr", "projectors.json", "curvature.json", "frame.json", "mesh.ply", "port.json"})
    CHECK_MESSAGE(fs::exists(kDir / "own" / f), f);
  CHECK_FALSE(fs::exists(kDir / "own" / "highlight.exr"));  // the fake has no coverage
  CHECK(g_searches == 1);                                   // one light, one frame
  const nlohmann::json port = read_json(kDir / "own" / "port.json");
  CHECK(port["program"] == "glint-flat");
  CHECK(port["device"] == "flat device 1.0");
  CHECK(port["stages"]["image.exr"] == "port");
  CHECK(port["stages"]["projectors.json"] == "port");
  CHECK(port["stages"]["curvature.json"] == "reference");
  // Its own search found nothing: no projectors (glint's would find one).
  CHECK(read_json(kDir / "own" / "projectors.json")["projectors"].empty());
  CHECK(read_json(kDir / "own" / "frame.json")["width"] == 32);

  // --cpu-points: glint's search; the projectors document says so.
  REQUIRE(run({kScene, "--size", "32x32", "--cpu-points", "--dump", (kDir / "cpu").string()}) == 0);
  CHECK(read_json(kDir / "cpu" / "port.json")["stages"]["projectors.json"] == "reference");
  CHECK(read_json(kDir / "cpu" / "projectors.json")["projectors"].size() == 1);
  CHECK(g_searches == 1);
}

TEST_CASE("port command line: exit codes, and all outputs or none") {
  const fs::path kDir = kScratch / "codes";
  fs::remove_all(kDir);
  g_value = 0.25f, g_available = true;
  CHECK(run({kScene}) == 2);                                                   // no -o, no --dump
  CHECK(run({kScene, "-o", (kDir / "a.png").string()}) == 2);                  // -o names an EXR
  CHECK(run({kScene, "-o", (kDir / "a.exr").string(), "--frame", "1"}) == 2);  // one frame only
  const std::string ss = (kDir / "ss.json").string();
  fs::create_directories(kDir);
  std::ofstream(ss)
      << R"({"image": {"width": 8, "height": 8, "samples": 2}, "mesh": {"procedural": "sphere"}})";
  CHECK(run({ss, "-o", (kDir / "ss.exr").string()}) == 2);              // a feature the port lacks
  CHECK(run({kScene, "-o", (kDir / "l.exr").string()}, {0, 8}) == 2);   // beyond its shaders
  CHECK(run({kScene, "--gpu", "-o", (kDir / "b.exr").string()}) == 1);  // no such device
  CHECK(run({"info"}) == 0);
  g_available = false;
  CHECK(run({"info"}) == 1);
  g_available = true;
  // A frame the writer refuses (NaN) fails the run, and nothing of it is written.
  g_value = std::nanf("");
  CHECK(run({kScene, "--size", "16x16", "-o", (kDir / "nan.exr").string(), "--dump",
             (kDir / "nan").string()}) == 1);
  CHECK_FALSE(fs::exists(kDir / "nan.exr"));
  CHECK_FALSE(fs::exists(kDir / "nan" / "port.json"));
  g_value = 0.25f;
  CHECK(run({kScene, "--size", "16x16", "-o", (kDir / "ok.exr").string()}) == 0);
  CHECK(fs::exists(kDir / "ok.exr"));
}

TEST_CASE("port command line: the device closes before the outputs are committed") {
  const fs::path kDir = kScratch / "finish";
  fs::remove_all(kDir);
  g_value = 0.25f, g_available = true, g_finish_fails = false, g_finished = 0;
  REQUIRE(run({kScene, "--size", "16x16", "-o", (kDir / "a.exr").string()}) == 0);
  CHECK(g_finished == 1);  // once, after the renderer was gone
  CHECK(fs::exists(kDir / "a.exr"));
  // An error the device reports only as it closes fails the run, and nothing is written.
  g_finish_fails = true;
  CHECK(run({kScene, "--size", "16x16", "-o", (kDir / "b.exr").string(), "--dump",
             (kDir / "b").string()}) == 1);
  CHECK_FALSE(fs::exists(kDir / "b.exr"));
  CHECK_FALSE(fs::exists(kDir / "b" / "port.json"));
  CHECK(run({"info"}) == 1);
  CHECK(run({"bench", kScene, "--size", "16x16", "--frames", "1", "--warmup", "0"}) == 1);
  g_finish_fails = false;
}

TEST_CASE("port bench: every frame counted once, frame_ms the median of whole frames") {
  port::BenchTimes times;
  const double cpu[] = {3, 1, 2};
  for (double c : cpu) times.add(c, {10 * c, 0.5});
  CHECK(times.frames() == 3);
  const auto j = times.summary();
  CHECK(j["frame_ms"].get<double>() == doctest::Approx(2 + 20 + 0.5));
  CHECK(j["draw_ms"].get<double>() == doctest::Approx(20));
  CHECK(j["stages_ms"]["projectors_and_walk"].get<double>() == doctest::Approx(2));
  CHECK(j["fps"].get<double>() == doctest::Approx(1000.0 / 22.5));
}

namespace {

// Records what the kit's draw asks of it, in order.
class RecordingRenderer final : public port::SceneRenderer {
 public:
  using SceneRenderer::SceneRenderer;
  std::vector<std::string> calls;

 private:
  void render(const port::Frame& frame) override {
    calls.push_back("render " + std::to_string(frame.inputs.width));
  }
  void read_back(image::Image& image) override {
    calls.push_back("read_back " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " " + std::to_string(image.channels.size()));
    for (float& v : image.pixels) v = 0.5f;
  }
};

}  // namespace

TEST_CASE("port renderer: draw renders, then reads back into the frame's RGBA image, timed") {
  const scene::Scene scene = scene::load_scene(kScene);
  ThreadPool pool(1);
  port::FrameSource source(scene, pool);
  RecordingRenderer renderer(source);
  const port::Frame& frame = source.frame(0, 24, 16);
  port::DrawTimes times{-1, -1};
  const image::Image image = renderer.draw(frame, &times);
  CHECK(renderer.calls == std::vector<std::string>{"render 24", "read_back 24x16 4"});
  CHECK(image.channels == std::vector<std::string>{"R", "G", "B", "A"});
  CHECK(image.pixels == std::vector<float>(24 * 16 * 4, 0.5f));
  CHECK(times.draw_ms >= 0);
  CHECK(times.readback_ms >= 0);
  renderer.draw(frame, nullptr);  // no times asked for
  CHECK(renderer.calls.size() == 4);
}
