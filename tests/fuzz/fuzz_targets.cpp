#include "fuzz_targets.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "glint/core/error.h"
#include "glint/image/read_image.h"
#include "glint/mesh/load_mesh.h"
#include "glint/scene/scene.h"

namespace glint::fuzz {

namespace {

namespace fs = std::filesystem;

// This process's scratch file with the given extension, holding the input.
fs::path scratch(const char* extension, const uint8_t* data, size_t size) {
  const fs::path p =
      fs::temp_directory_path() / ("glint_fuzz_" + std::to_string(::getpid()) + extension);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

// Runs f; InputError is the expected answer to bad input, anything else a finding.
template <class F>
int guarded(const char* what, F&& f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glint fuzz %s: unexpected exception: %s\n", what, e.what());
    std::abort();
  }
  return 0;
}

int mesh(const char* extension, const uint8_t* data, size_t size) {
  const fs::path p = scratch(extension, data, size);
  return guarded(extension, [&] { mesh::load_mesh(p); });
}

}  // namespace

int off(const uint8_t* data, size_t size) { return mesh(".off", data, size); }
int obj(const uint8_t* data, size_t size) { return mesh(".obj", data, size); }
int ply(const uint8_t* data, size_t size) { return mesh(".ply", data, size); }

int scene(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return guarded("scene", [&] { scene::parse_scene(text, "fuzz.json"); });
}

int image(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const fs::path p = scratch(data[0] % 2 ? ".png" : ".exr", data + 1, size - 1);
  return guarded("image", [&] { image::read_image(p); });
}

Target find_target(const std::string& name) {
  if (name == "off") return off;
  if (name == "obj") return obj;
  if (name == "ply") return ply;
  if (name == "scene") return scene;
  if (name == "image") return image;
  return nullptr;
}

}  // namespace glint::fuzz
