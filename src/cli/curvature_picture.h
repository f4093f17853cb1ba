// cli/curvature_picture.h -- `glint curvature --png`: the curvature field as a picture.
//
// Conventions
//  - Orthographic view from above-front-right (yaw 0.6, pitch 0.45 rad) of the mesh in its
//    own coordinates, fitted to the left part of a 900 x 700 image; a colour bar on the right.
//  - Colour: mean curvature H = (kappa_max + kappa_min) / 2 on a blue-white-red scale
//    (-range .. 0 .. +range; range = the 95th percentile of |H|), shaded by |N . view|;
//    short dark lines along e_max at vertices whose frame is the curvature frame
//    (anisotropy weight >= 0.5).
//  - Drawn by raster::Renderer (the pipeline every render uses: its fill rule, its depth
//    buffer), written by the image module's write_png (sRGB, srgb.h).
#pragma once

#include <string>
#include <vector>

#include "glint/core/parallel.h"
#include "glint/curvature/curvature_tensor.h"
#include "glint/image/image.h"
#include "glint/mesh/triangle_mesh.h"

namespace glint::cli {

// The q-quantile of `values` by nearest rank (q in [0, 1]: 0 the minimum, 1 the maximum); 0
// when empty. The picture's colour range and `glint curvature`'s summary use it.
double percentile(std::vector<double> values, double q);

// The picture, linear RGB (the caller writes it with write_png, sRGB-encoded), and its colour
// range (the |H| that maps to full red or blue), which the caller reports.
struct CurvaturePicture {
  image::Image image;
  double range = 0;
};
CurvaturePicture draw_curvature_picture(const mesh::TriangleMesh& mesh,
                                        const curvature::CurvatureField& field, ThreadPool& pool);

}  // namespace glint::cli
