// tests/module_graph/undeclared_include.cpp -- compiled as a dependent of glint_raster alone:
// raster does not declare mesh, so mesh's headers must not be found and this file must
// fail to compile (test "graph: undeclared include fails to compile").
#include "glint/mesh/triangle_mesh.h"
#include "glint/raster/pipeline.h"

namespace {
[[maybe_unused]] glint::mesh::TriangleMesh probe_mesh() { return {}; }
}  // namespace
