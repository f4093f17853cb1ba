// ports/vk/vk_points.h -- the maximum specular points' per-triangle solve (docs/method.md §2,
// paper eqs. 4-6) as a Vulkan compute shader in float32 (the kit's points.comp, glint-gl's
// too), as a GPU port would run it (glint-vk's points unless --cpu-points).
//
// One invocation per triangle (include/glint/port/glsl/point_search.glsl); the triangles that
// pass come back as candidates, in increasing triangle order. What is sequential by nature (the
// merge of candidates from triangles that share a vertex, the frame at each point, the facing test)
// is glint's seam of the search (highlight::finish_specular_points), run on the CPU as glint
// runs it (port/frame_source.h). Object space throughout, like glint's points.
// Not supported (the caller refuses the scene, exit 2): "solve": "exact" and "ridges".
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "glint/highlight/specular_points.h"
#include "glint/mesh/triangle_mesh.h"
#include "glint/port/device_data.h"
#include "vk/vk_context.h"
#include "vk/vk_memory.h"

namespace glint_vk {

class VkPointSearch final : public glint::port::DevicePointSearch {
 public:
  // Reads the port's vertex and index buffers (port/device_data.h's layouts, made with
  // VK_BUFFER_USAGE_STORAGE_BUFFER_BIT), which must live while it searches.
  VkPointSearch(VulkanContext& vk, const Buffer& vertices, const Buffer& indices,
                int32_t triangle_count);
  ~VkPointSearch() override;

 private:
  const glm::vec4* dispatch(const glint::port::SearchUniforms& search) override;

  VulkanContext& vk_;
  Commands commands_;
  Buffer results_;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace glint_vk
