// src/cli/version.h -- what `glint --version` prints and every report and JUnit file
// carries: glint's version (CMake's project version), the commit of the source it was built
// from, the build type and compiler, and the versions of the libraries it was built with and
// runs with (OpenEXR's C core, libpng and zlib as loaded; the header-only ones as compiled;
// OpenImageIO as the module glint_oiio.so was built, without loading it).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace glint::cli {

// {"version": "0.1.0", "commit": "...", "build": "Release", "compiler": "GCC 12.2.0",
//  "libraries": {"OpenEXR": "3.1.5", ...}}
nlohmann::json version_info();

// Two lines: "glint 0.1.0 (commit ..., Release, GCC 12.2.0)" and "libraries: ...".
std::string version_text();

// The first line of version_text(), without the trailing newline.
std::string version_line();

}  // namespace glint::cli
