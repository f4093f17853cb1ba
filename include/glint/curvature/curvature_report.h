// glint/curvature/curvature_report.h -- the curvature field as data for other programs: the
// per-vertex CSV that `glint curvature --csv` and `glint render --dump` write, and a compact
// summary that golden files keep (a GPU port or a second build compares these numbers).
//
// CSV: a header line, then one row per vertex in the mesh's own coordinates and order:
//   vertex,x,y,z,nx,ny,nz,kappa_max,kappa_min,emax_x,emax_y,emax_z,emin_x,emin_y,emin_z
// with every double printed to round-trip precision (%.17g).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "glint/curvature/curvature_tensor.h"

namespace glint::curvature {

std::string curvature_csv(const mesh::TriangleMesh& mesh, const CurvatureField& field);

// {"version": 1, "vertices", "radius_used", "mean_edge_length", "skipped", "kappa_max": {min,
// median, max, mean}, "kappa_min": {...}, "anisotropic_fraction"} -- order statistics, so they do
// not depend on summation order.
nlohmann::json curvature_summary(const CurvatureField& field);

}  // namespace glint::curvature
