// ports/vk/vk_renderer.h -- one scene's frames drawn with Vulkan 1.3 and SPIR-V.
//
// What is shared with glint's library, as the paper shares its set-up on the CPU: the scene
// file, the prepared scene (mesh with its render normals, curvature field, highlight
// texture), each frame's inputs and projectors with their kept triangles (port/
// frame_source.h). What is the port's own: the point search (vk_points.h), each projector's
// frame and matrices (the kit's eqs. 7-9, port/projector.h), every pipeline, draw, barrier
// and the read-back.
//
// Vulkan conventions chosen to meet glint's (README "Conventions"; docs/porting.md, "Vulkan:
// the port author's checklist", says why each is so):
//  - clip space is glint's (z/w in [0, 1], NDC y = +1 at the top row): the matrices are
//    glint's, and the one y flip is a viewport of negative height (y = height, height =
//    -height; core since Vulkan 1.1), so row 0 of the colour target is the picture's top;
//  - counter-clockwise front faces (Vulkan decides facing in framebuffer coordinates, where
//    the flipped viewport keeps glint's on-screen orientation), back faces culled, depth test
//    LESS into D32_SFLOAT cleared to 1, the highlight passes LESS_OR_EQUAL without writes;
//  - an R32G32B32A32_SFLOAT colour target (no sRGB format anywhere: the EXR is linear);
//  - N x N supersampling: the frame drawn at N times the size, resolved by a compute pass in
//    raster::resolve_box's order straight into a host-visible buffer (one sample per pixel:
//    a copy);
//  - one render pass of one subpass for the base and highlight passes, whose attachments stay
//    in their attachment layouts: every layout transition is a synchronization2 barrier
//    recorded where the image changes use (vk_renderer.cpp). A render pass object rather
//    than dynamic rendering, because the synchronization validation of Debian 12's layer
//    (1.3.239) does not see dynamic rendering's attachment accesses, and the port's barriers
//    are to be checked by it.
// Output: glint::image::Image with channels R, G, B, A, row 0 at the top.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "glint/image/image.h"
#include "glint/port/command_line.h"
#include "glint/port/frame_source.h"
#include "glint/port/frame_uniforms.h"
#include "glint/render/frame_inputs.h"
#include "vk/push_constants.h"
#include "vk/vk_context.h"
#include "vk/vk_memory.h"

namespace glint_vk {

class VkRenderer final : public glint::port::SceneRenderer {
 public:
  VkRenderer(VulkanContext& vk, const glint::port::FrameSource& source);
  ~VkRenderer() override;

 private:
  void render(const glint::port::Frame& frame) override;
  void read_back(glint::image::Image& image) override;
  void create_render_pass();
  void create_layouts();
  void create_pipelines();
  void upload_mesh();
  void upload_texture();
  void ensure_targets(int width, int height);
  void fill_uniforms(const glint::render::FrameInputs& in);
  // The kept triangles' indices of every projector, in order, into highlight_indices_.
  void collect_highlight_indices(
      const std::vector<glint::highlight::HighlightProjector>& projectors);
  void record(VkCommandBuffer cb, const glint::port::Frame& frame);
  VkPipeline graphics_pipeline(VkShaderModule vs, VkShaderModule fs, bool highlight);

  VulkanContext& vk_;
  Commands commands_;

  VkDescriptorSetLayout frame_set_layout_ = VK_NULL_HANDLE;    // uniforms
  VkDescriptorSetLayout texture_set_layout_ = VK_NULL_HANDLE;  // highlight texture
  VkDescriptorSetLayout resolve_set_layout_ = VK_NULL_HANDLE;  // target + read-back
  VkPipelineLayout graphics_layout_ = VK_NULL_HANDLE, resolve_layout_ = VK_NULL_HANDLE;
  VkPipeline base_ = VK_NULL_HANDLE, highlight_ = VK_NULL_HANDLE, resolve_ = VK_NULL_HANDLE;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  VkFramebuffer framebuffer_ = VK_NULL_HANDLE;  // of the current targets
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet frame_set_ = VK_NULL_HANDLE, texture_set_ = VK_NULL_HANDLE,
                  resolve_set_ = VK_NULL_HANDLE;
  VkSampler highlight_sampler_ = VK_NULL_HANDLE, fetch_sampler_ = VK_NULL_HANDLE;

  Buffer vertices_, indices_, uniforms_, highlight_index_buffer_, readback_;
  Image texture_, colour_, depth_;
  uint32_t index_count_ = 0;
  std::vector<uint32_t> highlight_indices_;
  int width_ = 0, height_ = 0;  // of the output; the targets are samples times that
  glint::port::FrameUniforms frame_uniforms_;
};

}  // namespace glint_vk
