// The frame range of `glint render` and of every port (core/args.h: parse_frames,
// FrameOutput, OutputNames::claim of a frame's outputs): one helper, its values and its errors.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "glint/core/args.h"

namespace glint {
namespace {

const CommandSpec kSpec{"render",
                        "SCENE [options]",
                        "a command with a frame range",
                        0,
                        0,
                        {{"-o", "OUT", "output"},
                         {"--png", "PNG", "output"},
                         {"--frame", "K", "frame"},
                         {"--frames", "A:B", "frames"}}};

Args parse(std::vector<std::string> words) {
  words.insert(words.begin(), "glint");
  words.insert(words.begin() + 1, "render");
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  return Args::parse(kSpec, int(argv.size()), argv.data(), 2);
}

// The UsageError's message, or "" when none is thrown.
template <class F>
std::string usage_error(F&& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("frame range: --frame K, --frames A:B, or frame 0") {
  const FrameRange none = parse_frames(parse({}), 90);
  CHECK((none.first == 0 && none.last == 0 && !none.range));
  const FrameRange one = parse_frames(parse({"--frame", "89"}), 90);
  CHECK((one.first == 89 && one.last == 89 && !one.range));
  const FrameRange range = parse_frames(parse({"--frames", "2:4"}), 90);
  CHECK((range.first == 2 && range.last == 4 && range.range));
  const FrameRange single = parse_frames(parse({"--frames", "7"}), 90);
  CHECK((single.first == 7 && single.last == 7 && single.range));
}

TEST_CASE("frame range: its errors name the command, the option and the scene's frames") {
  CHECK(usage_error([] {
          parse_frames(parse({"--frame", "1", "--frames", "0:2"}), 90);
        }) == "glint render: give --frame or --frames, not both");
  CHECK(usage_error([] {
          parse_frames(parse({"--frames", "5:3"}), 90);
        }) == "--frames: expected FRAME or FIRST:LAST with 0 <= FIRST <= LAST, got '5:3'");
  CHECK(usage_error([] {
          parse_frames(parse({"--frame", "-1"}), 90);
        }) == "glint render: --frame must be an integer in [0, 1000000], got '-1'");
  // The first frame past the last is refused, the last is not.
  CHECK(usage_error([] {
          parse_frames(parse({"--frames", "0:90"}), 90);
        }) ==
        "glint render: --frames: frame 90 is past the scene's last frame (90 frames, 0 to 89)");
  CHECK(usage_error([] { parse_frames(parse({"--frames", "0:89"}), 90); }).empty());
  CHECK(usage_error([] {
          parse_frames(parse({"--frame", "1"}), 1);
        }) == "glint render: --frame: frame 1 is past the scene's last frame (1 frame, 0 to 0)");
}

TEST_CASE("frame range: each frame's output name, and two outputs naming one file refused") {
  const FrameRange one = parse_frames(parse({"--frame", "3"}), 90);
  const FrameOutput plain("out.exr", "-o", one, "glint render");
  CHECK(plain.path(3) == "out.exr");  // one frame: the name as given, % and all
  const FrameRange range = parse_frames(parse({"--frames", "8:10"}), 90);
  CHECK(usage_error([&] { FrameOutput("out.exr", "-o", range, "glint render"); }) ==
        "glint render: -o must hold exactly one %d-style pattern with --frames");
  const FrameOutput exr("out_%03d.exr", "-o", range, "glint render");
  CHECK(exr.path(9) == "out_009.exr");

  OutputNames names("glint render");
  names.claim(exr, range);
  const FrameOutput again("out_%03d.exr", "--png", range, "glint render");
  CHECK(usage_error([&] { names.claim(again, range); }) ==
        "glint render: --png (frame 8) and -o (frame 8) are the same file out_008.exr");
}

}  // namespace glint
