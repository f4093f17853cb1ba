// src/curvature/curvature_walk.h -- the reference for the paper ball's compact walk. Private to
// the module (and its tests).
#pragma once

#include "glint/curvature/curvature_tensor.h"

namespace glint::curvature::detail {

// compute_curvature with the paper's ball gathered by the general per-half-edge walk (the
// exact ball's) instead of the compact per-edge layout compute_curvature uses: the two must
// agree bit for bit.
CurvatureField compute_curvature_general_walk(const mesh::TriangleMesh& mesh,
                                              const mesh::MeshAdjacency& adjacency,
                                              const CurvatureOptions& options, ThreadPool& pool);

}  // namespace glint::curvature::detail
