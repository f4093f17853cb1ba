// glint --version (see version.h).
#include "cli/version.h"

#include <png.h>
#include <zlib.h>

#include <CGAL/version_macros.h>
#include <OpenEXR/openexr_base.h>
#include <Eigen/Core>
#include <glm/detail/setup.hpp>

#include "glint_commit.h"  // GLINT_COMMIT, made at build time (cmake/GlintCommit.cmake)

#ifndef GLINT_VERSION
#define GLINT_VERSION "unknown"
#endif
#ifndef GLINT_BUILD_TYPE
#define GLINT_BUILD_TYPE "unknown"
#endif
#ifndef GLINT_OIIO_VERSION
#define GLINT_OIIO_VERSION ""
#endif

namespace glint::cli {

namespace {

std::string dotted(int a, int b, int c) {
  return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
}

}  // namespace

nlohmann::json version_info() {
  int maj = 0, min = 0, patch = 0;
  const char* extra = nullptr;
  exr_get_library_version(&maj, &min, &patch, &extra);
  nlohmann::json libraries = {
      {"OpenEXR", dotted(maj, min, patch) + (extra && *extra ? std::string(extra) : "")},
      {"libpng", png_get_libpng_ver(nullptr)},
      {"zlib", zlibVersion()},
      {"CGAL", CGAL_VERSION_STR},
      {"Eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
      {"glm", dotted(GLM_VERSION_MAJOR, GLM_VERSION_MINOR, GLM_VERSION_PATCH) + "." +
                  std::to_string(GLM_VERSION_REVISION)},
      {"nlohmann_json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                               NLOHMANN_JSON_VERSION_PATCH)},
  };
  if (*GLINT_OIIO_VERSION) libraries["OpenImageIO"] = GLINT_OIIO_VERSION;
#if defined(__clang__)
  const std::string compiler = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  const std::string compiler = std::string("GCC ") + __VERSION__;
#else
  const std::string compiler = "unknown";
#endif
  return {{"version", GLINT_VERSION},
          {"commit", GLINT_COMMIT},
          {"build", GLINT_BUILD_TYPE},
          {"compiler", compiler},
          {"libraries", libraries}};
}

std::string version_line() {
  const nlohmann::json v = version_info();
  return "glint " + v["version"].get<std::string>() + " (commit " + v["commit"].get<std::string>() +
         ", " + v["build"].get<std::string>() + ", " + v["compiler"].get<std::string>() + ")";
}

std::string version_text() {
  const nlohmann::json v = version_info();
  std::string libs;
  for (const auto& [name, version] : v["libraries"].items()) {
    libs += (libs.empty() ? "" : ", ") + name + " " + version.get<std::string>();
    if (name == "OpenImageIO") libs += " (module glint_oiio.so, loaded only for other formats)";
  }
  return version_line() + "\nlibraries: " + libs + "\n";
}

}  // namespace glint::cli
