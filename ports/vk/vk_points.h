// ports/vk/vk_points.h -- the maximum specular points' per-triangle solve (docs/method.md §2,
// paper eqs. 4-6) as a Vulkan compute shader in float32 (shaders/points.comp), as a GPU port
// would run it (`glint-vk --gpu-points`).
//
// One invocation per triangle: the halfway vectors at its vertices, the scaled column-pivoted
// QR of the 3x2 system, the rank, residual and barycentric tests; the triangles that pass come
// back as candidates, in increasing triangle order. What is sequential by nature (the merge
// of candidates from triangles that share a vertex, the frame at each point, the facing test)
// is glint's seam of the search, run on the CPU as glint runs it. Object space throughout,
// like glint's points.
// Not supported (the caller refuses the scene, exit 2): "solve": "exact" and "ridges".
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "glint/highlight/specular_points.h"
#include "glint/mesh/triangle_mesh.h"
#include "vk/vk_context.h"
#include "vk/vk_memory.h"

namespace glint_vk {

// One triangle's solution that passed its tests.
struct Candidate {
  int32_t triangle = -1;
  double alpha = 0, beta = 0, relative_residual = 0;
};

class VkPointSearch {
 public:
  VkPointSearch(VulkanContext& vk, const glint::mesh::TriangleMesh& mesh);
  ~VkPointSearch();
  VkPointSearch(const VkPointSearch&) = delete;
  VkPointSearch& operator=(const VkPointSearch&) = delete;

  // The candidates of one light, in increasing triangle order.
  std::vector<Candidate> candidates(const glint::highlight::ObjectLight& light,
                                    const glint::highlight::ObjectEye& eye,
                                    const glint::highlight::SpecularPointOptions& options);

 private:
  VulkanContext& vk_;
  int32_t triangles_ = 0;
  Commands commands_;
  Buffer positions_, normals_, indices_, results_;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace glint_vk
