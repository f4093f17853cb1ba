// A golden check linked against a deliberately broken renderer (tests/cli/golden.cmake
// compiles a patched copy of one raster source into this program in place of the real one).
// It must FAIL: this is the test that `glint golden check` catches a rasterization fault.
//
// usage: glint_golden_fault SCENES_DIR GOLDEN_DIR NAME
// Prints the check's line; exits 0 when the check fails as it must, 1 when it passes (the
// fault went unnoticed) or cannot run.
#include <iostream>

#include "glint/golden/golden_check.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: glint_golden_fault SCENES_DIR GOLDEN_DIR NAME\n";
    return 1;
  }
  try {
    const std::string name = argv[3];
    for (const auto& scene : glint::golden::list_scenes(argv[1])) {
      if (scene.name != name) continue;
      glint::ThreadPool pool(1);
      const glint::golden::GoldenManifest manifest =
          glint::golden::load_manifest(std::filesystem::path(argv[2]) / "manifest.json");
      const glint::golden::SceneCheck c =
          glint::golden::check_scene(scene, argv[2], manifest, pool);
      std::cout << glint::golden::status_name(c.status) << " " << c.name << ": " << c.message
                << "\n";
      std::cout << "max error " << c.image.max_error << ", " << c.image.pixels_over_fail << " of "
                << c.image.pixels << " pixels over fail\n";
      return c.status == glint::golden::SceneCheck::Status::kFail ? 0 : 1;
    }
    std::cerr << "no scene " << name << "\n";
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
  }
  return 1;
}
