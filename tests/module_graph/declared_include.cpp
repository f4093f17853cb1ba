// tests/module_graph/declared_include.cpp -- compiled as a dependent of glint_raster alone:
// raster declares core, so core's and raster's headers are reachable. This file must
// compile (the control for undeclared_include.cpp: the probe fails for the include, not for
// the set-up).
#include "glint/core/error.h"
#include "glint/raster/pipeline.h"

namespace {
[[maybe_unused]] glint::InputError probe_error() { return {"probe", "here", "declared"}; }
}  // namespace
