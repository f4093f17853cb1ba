// glint/render/scene_preparation.h -- the one-time work of a scene: its mesh (loaded or
// built, refused when float world positions cannot hold it: render/precision.h) and, for
// scenes with highlights, the mesh's adjacency, the curvature field in object space and the
// highlight texture. Every frame of the scene (render_frame.h, a port's frame source) then
// reads it unchanged.
//
// Conventions: object space of the mesh (scene units); the curvature field's fallback
// reference is the camera's right in object space at frame 0 unless the scene names one.
#pragma once

#include <optional>

#include "glint/core/parallel.h"
#include "glint/curvature/curvature_tensor.h"
#include "glint/highlight/search_clusters.h"
#include "glint/mesh/adjacency.h"
#include "glint/mesh/load_mesh.h"
#include "glint/mesh/triangle_mesh.h"
#include "glint/raster/sampler.h"
#include "glint/scene/scene.h"

namespace glint::render {

// What a scene with highlights needs once: adjacency for the walks, the curvature field in
// object space (it holds under the object's rigid motion), the search's clusters and the
// highlight texture.
struct HighlightResources {
  mesh::MeshAdjacency adjacency;
  highlight::SearchClusters search_clusters;  // highlight/search_clusters.h
  curvature::CurvatureField
      curvature;  // also the highlight stages' frames (highlight/principal_frames.h)
  raster::Texture texture;
  double mesh_radius = 0;  // bounding-sphere radius about the bounding box's centre, object space
  double adjacency_ms = 0, clusters_ms = 0, curvature_ms = 0, texture_ms = 0;
};

struct PreparedScene {
  mesh::TriangleMesh mesh;
  mesh::MeshLoadReport load_report;
  std::optional<HighlightResources> highlights;  // only when the scene has highlights
  double load_ms = 0;                            // reading or building the mesh
  double preprocess_ms = 0;  // adjacency, clusters, curvature, textures (0 when not needed)
};

PreparedScene prepare_scene(const scene::Scene& scene, ThreadPool& pool);

}  // namespace glint::render
