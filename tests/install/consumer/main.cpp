// consumer SCENE: renders SCENE with the installed glint libraries, compares the frame with
// itself per value and by FLIP, and reads a port manifest: what a port's harness does with
// glint::render, glint::diff and glint::golden. Prints one line; exit 0 when all agree.
#include <iostream>

#include <nlohmann/json.hpp>

#include "glint/diff/diff_images.h"
#include "glint/diff/flip.h"
#include "glint/golden/manifest.h"
#include "glint/render/render_frame.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer SCENE\n";
    return 2;
  }
  glint::ThreadPool pool(2);
  const glint::scene::Scene scene = glint::scene::load_scene(argv[1]);
  const glint::render::PreparedScene prepared = glint::render::prepare_scene(scene, pool);
  const glint::image::Image frame =
      glint::render::render_frame(scene, prepared, glint::render::FrameRequest{}, pool).image;
  const glint::diff::DiffResult same = glint::diff::diff_images(frame, frame, {});
  const glint::diff::flip::Result flip =
      glint::diff::flip::compare(frame, frame, glint::diff::flip::Options{}, pool);
  const glint::golden::GoldenManifest manifest = glint::golden::parse_manifest(
      nlohmann::json::parse(R"({"default": {"image": {"fail": 1e-3}, "flip": {"ppd": 67}}})"),
      "inline");
  const bool ok = same.verdict == glint::diff::DiffResult::Verdict::kPass && flip.computed &&
                  flip.figures.max == 0 && manifest.for_scene("x").flip.enabled;
  std::cout << "consumer: rendered " << frame.width << "x" << frame.height << ", diff "
            << (same.verdict == glint::diff::DiffResult::Verdict::kPass ? "PASS" : "not PASS")
            << ", FLIP max " << flip.figures.max << ", manifest fail "
            << manifest.for_scene("x").image.fail << (ok ? ": ok" : ": WRONG") << "\n";
  return ok ? 0 : 1;
}
