// ports/vk/vk_renderer.cpp -- pipelines, descriptors, the frame's commands and barriers (see
// the header). Fault builds (build/faults/glint-vk-NAME, ports/vk/CMakeLists.txt) change one
// thing each, under GLINT_VK_FAULT_<NAME>; nothing here is a run-time option.
#include "vk/vk_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "glint/port/device_data.h"
#include "glint/port/projector.h"
#include "glint/raster/pipeline.h"
#include "glint/raster/sampler.h"
#include "glint/render/camera.h"
#include "glint/render/frame_inputs.h"
#include "glint/shading/material.h"
#include "vk/spirv.h"
#include "vk/vk_points.h"
#include "vk/vk_sync.h"

namespace glint_vk {
namespace {

constexpr VkFormat kColourFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
#ifdef GLINT_VK_FAULT_SRGB_TEXTURE  // fault: the highlight texture in an 8-bit sRGB format
constexpr VkFormat kTextureFormat = VK_FORMAT_R8G8B8A8_SRGB;
#else
constexpr VkFormat kTextureFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
#endif
constexpr uint32_t kResolveGroup = 8;  // resolve.comp's local size, each way

VkShaderModule shader_module(VulkanContext& vk, Shader shader) {
  const std::span<const uint32_t> words = spirv(shader);
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = words.size_bytes();
  info.pCode = words.data();
  VkShaderModule module = VK_NULL_HANDLE;
  vk.ok(vkCreateShaderModule(vk.device(), &info, nullptr, &module), shader_file(shader));
  return module;
}

}  // namespace

VkRenderer::VkRenderer(VulkanContext& vk, const glint::port::FrameSource& source)
    : SceneRenderer(source), vk_(vk), commands_(vk) {
  vk.require_format(kColourFormat,
                    VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                        VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT |
                        VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT,
                    "the blended float colour target");
  vk.require_format(kDepthFormat, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT,
                    "the float depth target");
  if (scene().highlights)
    vk.require_format(kTextureFormat,
                      VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                          VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                          VK_FORMAT_FEATURE_TRANSFER_DST_BIT,
                      "the bilinear float highlight texture");
  create_render_pass();
  create_layouts();
  create_pipelines();
  upload_mesh();
  uniforms_ =
      Buffer::host(vk, sizeof(glint::port::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  write_descriptor(vk.device(), frame_set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms_);
  if (scene().highlights) {
    upload_texture();
    adopt_point_search(
        std::make_unique<VkPointSearch>(vk, vertices_, indices_, int32_t(index_count_ / 3)));
  }
  vk.check("setting up the renderer");
}

VkRenderer::~VkRenderer() {
  const VkDevice d = vk_.device();
  vkDeviceWaitIdle(d);
  for (VkPipeline p : {base_, highlight_, resolve_}) vkDestroyPipeline(d, p, nullptr);
  vkDestroyFramebuffer(d, framebuffer_, nullptr);
  vkDestroyRenderPass(d, render_pass_, nullptr);
  vkDestroyPipelineLayout(d, graphics_layout_, nullptr);
  vkDestroyPipelineLayout(d, resolve_layout_, nullptr);
  vkDestroyDescriptorPool(d, pool_, nullptr);  // frees the sets
  for (VkDescriptorSetLayout l : {frame_set_layout_, texture_set_layout_, resolve_set_layout_})
    vkDestroyDescriptorSetLayout(d, l, nullptr);
  vkDestroySampler(d, highlight_sampler_, nullptr);
#ifndef GLINT_VK_FAULT_OBJECT_LEAK  // fault: an object left alive when the device goes
  vkDestroySampler(d, fetch_sampler_, nullptr);
#endif
}

// The base and highlight passes' one subpass: the colour target cleared to the background and
// stored, the depth target cleared to 1 and not stored. The attachments begin and end in their
// attachment layouts (the frame's barriers move them there and on, record()), so the render
// pass makes no transition of its own; its implicit external dependencies order nothing that
// the barriers do not.
void VkRenderer::create_render_pass() {
  VkAttachmentDescription attachments[2] = {};
  attachments[0].format = kColourFormat;
  attachments[0].samples = VK_SAMPLE_COUNT_1_BIT;
  attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[0].initialLayout = attachments[0].finalLayout =
      VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  attachments[1] = attachments[0];
  attachments[1].format = kDepthFormat;
  attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[1].initialLayout = attachments[1].finalLayout =
      VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  const VkAttachmentReference colour{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference depth{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &colour;
  subpass.pDepthStencilAttachment = &depth;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 2;
  info.pAttachments = attachments;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  vk_.ok(vkCreateRenderPass(vk_.device(), &info, nullptr, &render_pass_), "the render pass");
}

// Descriptor layout (docs/porting.md, the checklist): set 0 the frame's uniforms (every
// graphics stage), set 1 the highlight texture (the highlight pass's fragment stage); one
// pipeline layout for every graphics pipeline, so that set 0 stays bound from the base pass
// to the highlight passes (layouts must be identical up to a set, push-constant ranges
// included, for its binding to survive a pipeline change). The resolve has its own.
void VkRenderer::create_layouts() {
  const VkDevice d = vk_.device();
  const auto set_layout = [&](std::vector<VkDescriptorSetLayoutBinding> bindings) {
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = uint32_t(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    vk_.ok(vkCreateDescriptorSetLayout(d, &info, nullptr, &layout), "a descriptor set layout");
    return layout;
  };
  frame_set_layout_ =
      set_layout({{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
  texture_set_layout_ = set_layout(
      {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
  resolve_set_layout_ = set_layout(
      {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
       {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}});

  const VkDescriptorSetLayout graphics_sets[] = {frame_set_layout_, texture_set_layout_};
  const VkPushConstantRange projector{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                      sizeof(ProjectorPush)};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = 2;
  info.pSetLayouts = graphics_sets;
  info.pushConstantRangeCount = 1;
  info.pPushConstantRanges = &projector;
  vk_.ok(vkCreatePipelineLayout(d, &info, nullptr, &graphics_layout_), "the graphics layout");
  const VkPushConstantRange resolve{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(ResolvePush)};
  info.setLayoutCount = 1;
  info.pSetLayouts = &resolve_set_layout_;
  info.pPushConstantRanges = &resolve;
  vk_.ok(vkCreatePipelineLayout(d, &info, nullptr, &resolve_layout_), "the resolve layout");

  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.maxSets = 3;
  pool.poolSizeCount = 3;
  pool.pPoolSizes = sizes;
  vk_.ok(vkCreateDescriptorPool(d, &pool, nullptr, &pool_), "the descriptor pool");
  const VkDescriptorSetLayout layouts[] = {frame_set_layout_, texture_set_layout_,
                                           resolve_set_layout_};
  VkDescriptorSet sets[3];
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_;
  alloc.descriptorSetCount = 3;
  alloc.pSetLayouts = layouts;
  vk_.ok(vkAllocateDescriptorSets(d, &alloc, sets), "allocating descriptor sets");
  frame_set_ = sets[0];
  texture_set_ = sets[1];
  resolve_set_ = sets[2];

  // The highlight texture's sampler: bilinear, one level, clamped to a transparent black
  // border (GL_CLAMP_TO_BORDER with border 0), normalized coordinates with texel centres at
  // (i + 0.5) / size, as glint's sampler (raster/sampler.h) and D3D's.
  VkSamplerCreateInfo s{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  s.magFilter = VK_FILTER_LINEAR;
  s.minFilter = VK_FILTER_LINEAR;
  s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  s.addressModeU = s.addressModeV = s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  s.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  s.minLod = s.maxLod = 0.0f;
  vk_.ok(vkCreateSampler(d, &s, nullptr, &highlight_sampler_), "the highlight sampler");
  // The resolve reads texels by texelFetch, which no sampler state changes.
  s.magFilter = s.minFilter = VK_FILTER_NEAREST;
  s.addressModeU = s.addressModeV = s.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  vk_.ok(vkCreateSampler(d, &s, nullptr, &fetch_sampler_), "the resolve's sampler");
}

// The graphics pipeline state that glint's PipelineState fixes (raster/pipeline.h): fill,
// back faces culled, counter-clockwise front, depth LESS with writes for the base pass,
// LESS_OR_EQUAL without writes and the scene's blend for the highlight passes. Viewport and
// scissor are dynamic (the size can change between frames).
VkPipeline VkRenderer::graphics_pipeline(VkShaderModule vs, VkShaderModule fs, bool highlight) {
  const VkPipelineShaderStageCreateInfo stages[] = {
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT,
       vs, "main", nullptr},
      {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
       VK_SHADER_STAGE_FRAGMENT_BIT, fs, "main", nullptr}};
  // Interleaved float positions and normals; the highlight pass reads the positions only.
  const VkVertexInputBindingDescription binding{0, 6 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX};
  const VkVertexInputAttributeDescription attributes[] = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)}};
  VkPipelineVertexInputStateCreateInfo input{
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  input.vertexBindingDescriptionCount = 1;
  input.pVertexBindingDescriptions = &binding;
  input.vertexAttributeDescriptionCount = highlight ? 1 : 2;
  input.pVertexAttributeDescriptions = attributes;
  VkPipelineInputAssemblyStateCreateInfo assembly{
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_BACK_BIT;
#ifdef GLINT_VK_FAULT_FRONT_FACE  // fault: "the y flip reverses the winding", so clockwise
  raster.frontFace = VK_FRONT_FACE_CLOCKWISE;
#else
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
#endif
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{
      VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = highlight ? VK_FALSE : VK_TRUE;
  depth.depthCompareOp = highlight ? VK_COMPARE_OP_LESS_OR_EQUAL : VK_COMPARE_OP_LESS;
  // Vulkan's blend state starts all zero, and a zero colorWriteMask writes nothing: every
  // channel is named.
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                         VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  if (highlight) {
#ifdef GLINT_VK_FAULT_WRITE_MASK  // fault: the highlight pipeline's mask left at its zero
    blend.colorWriteMask = 0;
#endif
    blend.blendEnable = VK_TRUE;
    blend.colorBlendOp = blend.alphaBlendOp = VK_BLEND_OP_ADD;
    blend.srcColorBlendFactor = blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    switch (scene().highlights->blend) {
      case glint::raster::BlendMode::kAdd:
        blend.dstColorBlendFactor = blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        break;
      case glint::raster::BlendMode::kPremultipliedOver:  // dst = src + (1 - src.a) dst
#ifdef GLINT_VK_FAULT_STRAIGHT_ALPHA  // fault: over for straight alpha on a premultiplied texture
        blend.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
#endif
        blend.dstColorBlendFactor = blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        break;
      case glint::raster::BlendMode::kReplace:
        break;  // refused before any device work (port/limits.h)
    }
  }
  VkPipelineColorBlendStateCreateInfo colour{
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  colour.attachmentCount = 1;
  colour.pAttachments = &blend;
  const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamic_states;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.renderPass = render_pass_;
  info.subpass = 0;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &colour;
  info.pDynamicState = &dynamic;
  info.layout = graphics_layout_;
  VkPipeline pipeline = VK_NULL_HANDLE;
  vk_.ok(vkCreateGraphicsPipelines(vk_.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
         highlight ? "the highlight pipeline" : "the base pipeline");
  return pipeline;
}

void VkRenderer::create_pipelines() {
  Shader vs = Shader::kSurfaceVert, fs = Shader::kPhongFrag;
  switch (scene().material.model) {
    case glint::shading::ShadingModel::kPhong:
      break;
    case glint::shading::ShadingModel::kGouraud:
      vs = Shader::kGouraudVert;
      fs = Shader::kGouraudFrag;
      break;
    case glint::shading::ShadingModel::kCartoon:
      fs = Shader::kCartoonFrag;
      break;
  }
  std::vector<VkShaderModule> modules;
  const auto module = [&](Shader s) { return modules.emplace_back(shader_module(vk_, s)); };
  try {
    base_ = graphics_pipeline(module(vs), module(fs), false);
    if (scene().highlights)
      highlight_ =
          graphics_pipeline(module(Shader::kHighlightVert), module(Shader::kHighlightFrag), true);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                  nullptr,
                  0,
                  VK_SHADER_STAGE_COMPUTE_BIT,
                  module(Shader::kResolveComp),
                  "main",
                  nullptr};
    info.layout = resolve_layout_;
    vk_.ok(vkCreateComputePipelines(vk_.device(), VK_NULL_HANDLE, 1, &info, nullptr, &resolve_),
           "the resolve pipeline");
  } catch (...) {
    for (VkShaderModule m : modules) vkDestroyShaderModule(vk_.device(), m, nullptr);
    throw;
  }
  for (VkShaderModule m : modules) vkDestroyShaderModule(vk_.device(), m, nullptr);
}

void VkRenderer::upload_mesh() {
  const std::vector<float> vertices = glint::port::mesh_vertices(prepared().mesh);
  const std::vector<uint32_t> indices = glint::port::mesh_indices(prepared().mesh);
  index_count_ = uint32_t(indices.size());
  vertices_ = Buffer::device_local(
      vk_, vertices.data(), vertices.size() * sizeof(float),
      VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);  // and the search's
  indices_ =
      Buffer::device_local(vk_, indices.data(), indices.size() * sizeof(uint32_t),
                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

// The highlight texture as glint prepared it: linear, premultiplied RGBA, row 0 at the top,
// copied into the image row 0 first, which is Vulkan's v = 0; eq. 9's v = 0 is that top row.
void VkRenderer::upload_texture() {
  const glint::raster::Texture& t = prepared().highlights->texture;
  const std::vector<float> texels = glint::port::highlight_texels(prepared());
#ifdef GLINT_VK_FAULT_SRGB_TEXTURE
  std::vector<uint8_t> bytes(texels.size());
  for (size_t i = 0; i < texels.size(); ++i)
    bytes[i] = uint8_t(std::lround(std::clamp(texels[i], 0.0f, 1.0f) * 255.0f));
  Buffer staging = Buffer::host(vk_, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  std::memcpy(staging.mapped(), bytes.data(), bytes.size());
#else
  Buffer staging =
      Buffer::host(vk_, texels.size() * sizeof(float), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  std::memcpy(staging.mapped(), texels.data(), texels.size() * sizeof(float));
#endif
  staging.flush();
  texture_ = Image(vk_, uint32_t(t.width), uint32_t(t.height), kTextureFormat,
                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                   VK_IMAGE_ASPECT_COLOR_BIT);
  Commands commands(vk_);
  VkCommandBuffer cb = commands.begin();
  barrier(cb,
          {transition(texture_, {}, {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                      VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL)});
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {uint32_t(t.width), uint32_t(t.height), 1};
  vkCmdCopyBufferToImage(cb, staging.handle(), texture_.handle(),
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  barrier(cb, {transition(
                  texture_, {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                  {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT},
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)});
  commands.submit_and_wait("uploading the highlight texture");

  write_descriptor(vk_.device(), texture_set_, 0, highlight_sampler_, texture_.view(),
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  highlight_index_buffer_ = Buffer::host(vk_, 4096, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
}

void VkRenderer::ensure_targets(int width, int height) {
  if (width == width_ && height == height_) return;
  const uint32_t ss = uint32_t(scene().image.samples);
  vkDestroyFramebuffer(vk_.device(), framebuffer_, nullptr);  // before the views it names
  framebuffer_ = VK_NULL_HANDLE;
  colour_ = Image(vk_, uint32_t(width) * ss, uint32_t(height) * ss, kColourFormat,
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                      VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                  VK_IMAGE_ASPECT_COLOR_BIT);
  depth_ = Image(vk_, uint32_t(width) * ss, uint32_t(height) * ss, kDepthFormat,
                 VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
  const VkImageView views[] = {colour_.view(), depth_.view()};
  VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb.renderPass = render_pass_;
  fb.attachmentCount = 2;
  fb.pAttachments = views;
  fb.width = colour_.width();
  fb.height = colour_.height();
  fb.layers = 1;
  vk_.ok(vkCreateFramebuffer(vk_.device(), &fb, nullptr, &framebuffer_), "the framebuffer");
  readback_ = Buffer::host(vk_, VkDeviceSize(width) * VkDeviceSize(height) * 4 * sizeof(float),
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  write_descriptor(vk_.device(), resolve_set_, 0, fetch_sampler_, colour_.view(),
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  write_descriptor(vk_.device(), resolve_set_, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, readback_);
  width_ = width;
  height_ = height;
  vk_.check("creating the frame's targets");
}

// The frame's uniforms (the kit's, port/frame_uniforms.h); the fault builds change the clip
// matrix or the normal matrix's packing after the fact.
void VkRenderer::fill_uniforms(const glint::render::FrameInputs& in) {
  glint::port::FrameUniforms& u = frame_uniforms_;
  u = glint::port::frame_uniforms(scene(), in);
#ifdef GLINT_VK_FAULT_DEPTH_RANGE  // fault: OpenGL's clip depth, z/w in [-1, 1]
  glm::dmat4 gl_depth(1.0);
  gl_depth[2][2] = 2.0;
  gl_depth[3][2] = -1.0;
  u.clip_from_object = glm::mat4(gl_depth * in.camera.clip_from_world * in.world_from_object);
#endif
#ifdef GLINT_VK_FAULT_Y_FLIP_TWICE  // fault: y flipped in the projection too, not only by the
                                    // viewport
  glm::dmat4 flip(1.0);
  flip[1][1] = -1.0;
  u.clip_from_object = glm::mat4(flip * in.camera.clip_from_world * in.world_from_object);
#endif
#ifdef GLINT_VK_FAULT_MAT3_PACKING  // fault: glm::mat3's 36 bytes where std140 wants 48
  const glm::mat3 packed(glm::transpose(glm::inverse(glm::dmat3(in.world_from_object))));
  std::memcpy(u.normal_from_object, &packed, sizeof packed);
  std::memset(reinterpret_cast<char*>(u.normal_from_object) + sizeof packed, 0,
              sizeof u.normal_from_object - sizeof packed);
#endif
  std::memcpy(uniforms_.mapped(), &u, sizeof u);
  uniforms_.flush();
}

void VkRenderer::collect_highlight_indices(
    const std::vector<glint::highlight::HighlightProjector>& projectors) {
  glint::port::highlight_indices(prepared().mesh, projectors, &highlight_indices_);
  const VkDeviceSize bytes = highlight_indices_.size() * sizeof(uint32_t);
  if (bytes > highlight_index_buffer_.size())
    highlight_index_buffer_ = Buffer::host(vk_, bytes * 2, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  if (bytes > 0) std::memcpy(highlight_index_buffer_.mapped(), highlight_indices_.data(), bytes);
  highlight_index_buffer_.flush();
}

// The frame's commands, top to bottom: the targets into attachment layouts, one render pass
// for the base pass and every highlight pass (no barrier between them: attachment writes in
// one subpass are ordered by rasterization order), the colour target
// into a sampled layout, the resolve into the read-back buffer, the buffer made visible to
// the host. Host writes of the uniforms and indices need no barrier: vkQueueSubmit makes them
// visible.
void VkRenderer::record(VkCommandBuffer cb, const glint::port::Frame& frame) {
  const int width = frame.inputs.width, height = frame.inputs.height;
  const uint32_t ss = uint32_t(scene().image.samples);
  const uint32_t tw = uint32_t(width) * ss, th = uint32_t(height) * ss;
  // Who reads the colour target after the passes: the copy (one sample per pixel: a lavapipe
  // compute pass costs more than the frame's draws at 512 x 512) or the resolve.
  const bool copy = ss == 1;
  const Scope reader =
      copy ? Scope{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT}
           : Scope{VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
  [[maybe_unused]] const VkImageLayout read_layout =  // (not in the missing_barrier fault)
      copy ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  const Scope depth_tests{
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
  // The previous frame's contents are not kept (UNDEFINED: the targets are cleared); its
  // reader read the colour target and its depth tests used the depth target, so both wait
  // for those stages (write after read, write after write).
  barrier(cb, {transition(
                   colour_, {reader.stage, VK_ACCESS_2_NONE},
                   {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                   VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
               transition(depth_, depth_tests, depth_tests, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL)});

  const glm::vec4 bg = scene().image.background;
  VkClearValue clear[2];
  clear[0].color = {{bg.r, bg.g, bg.b, bg.a}};
  clear[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = render_pass_;
  begin.framebuffer = framebuffer_;
  begin.renderArea = {{0, 0}, {tw, th}};
  begin.clearValueCount = 2;
  begin.pClearValues = clear;
  vkCmdBeginRenderPass(cb, &begin, VK_SUBPASS_CONTENTS_INLINE);

  // The one y flip: NDC y = +1 (glint's top) lands on framebuffer row 0. Pixel centres are at
  // half-integers in Vulkan as in glint and D3D10+; the sub-pixel grid is the device's
  // (subPixelPrecisionBits; lavapipe's 8 are glint's 16.8).
#if defined(GLINT_VK_FAULT_VIEWPORT_ORIGIN)  // fault: negative height without moving the origin
  const VkViewport viewport{0.0f, 0.0f, float(tw), -float(th), 0.0f, 1.0f};
#else
  const VkViewport viewport{0.0f, float(th), float(tw), -float(th), 0.0f, 1.0f};
#endif
  const VkRect2D scissor{{0, 0}, {tw, th}};
  vkCmdSetViewport(cb, 0, 1, &viewport);
  vkCmdSetScissor(cb, 0, 1, &scissor);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, graphics_layout_, 0, 1, &frame_set_,
                          0, nullptr);
  const VkDeviceSize zero = 0;
  const VkBuffer vertex_buffer = vertices_.handle();
  vkCmdBindVertexBuffers(cb, 0, 1, &vertex_buffer, &zero);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, base_);
  vkCmdBindIndexBuffer(cb, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cb, index_count_, 1, 0, 0, 0);

  if (scene().highlights && !highlight_indices_.empty()) {
    const glint::scene::HighlightDesc& desc = *scene().highlights;
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, highlight_);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, graphics_layout_, 1, 1,
                            &texture_set_, 0, nullptr);
    vkCmdBindIndexBuffer(cb, highlight_index_buffer_.handle(), 0, VK_INDEX_TYPE_UINT32);
    uint32_t first = 0;
    for (const auto& hp : frame.projectors) {
      const uint32_t count = uint32_t(hp.triangles.size() * 3);
      if (count == 0) continue;
      ProjectorPush push;
      push.projector_clip_from_object = glm::mat4(glint::port::clip_from_object(hp.projector));
      push.tint = glm::vec4(
          desc.color * frame.inputs.lights[size_t(hp.light)].world.color * desc.intensity, 1.0f);
      vkCmdPushConstants(cb, graphics_layout_,
                         VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push,
                         &push);
      vkCmdDrawIndexed(cb, count, 1, first, 0, 0);
      first += count;
    }
  }
  vkCmdEndRenderPass(cb);

  // The frame into the read-back buffer: one sample per pixel is a copy, N x N samples the
  // compute resolve. Either way the colour target's attachment writes come first, and the
  // layout its reader needs.
#if defined(GLINT_VK_FAULT_MISSING_BARRIER)
  // fault: no barrier: the target is read while still in COLOR_ATTACHMENT_OPTIMAL
#elif defined(GLINT_VK_FAULT_BARRIER_STAGE)
  // fault: the right layouts, but no stage waited for: the transition and the reads race the
  // attachment writes
  barrier(cb,
          {transition(colour_, {}, reader, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, read_layout)});
#else
  barrier(cb, {transition(colour_,
                          {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                          reader, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, read_layout)});
#endif
  Scope written{reader.stage, VK_ACCESS_2_NONE};  // the read-back buffer's writer
  if (copy) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {uint32_t(width), uint32_t(height), 1};
    vkCmdCopyImageToBuffer(cb, colour_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           readback_.handle(), 1, &region);
    written.access = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  } else {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, resolve_);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, resolve_layout_, 0, 1,
                            &resolve_set_, 0, nullptr);
    const ResolvePush resolve{int32_t(width), int32_t(height), int32_t(ss), 0};
    vkCmdPushConstants(cb, resolve_layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof resolve,
                       &resolve);
    vkCmdDispatch(cb, (uint32_t(width) + kResolveGroup - 1) / kResolveGroup,
                  (uint32_t(height) + kResolveGroup - 1) / kResolveGroup, 1);
    written.access = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  }
  // The read-back buffer's writes made available to the host before the fence is signalled.
  barrier(cb, written, {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT});
}

void VkRenderer::render(const glint::port::Frame& frame) {
  ensure_targets(frame.inputs.width, frame.inputs.height);
  fill_uniforms(frame.inputs);
  if (scene().highlights) collect_highlight_indices(frame.projectors);
  VkCommandBuffer cb = commands_.begin();
  record(cb, frame);
  commands_.submit_and_wait("drawing the frame");
}

void VkRenderer::read_back(glint::image::Image& image) {
  readback_.invalidate();
  std::memcpy(image.pixels.data(), readback_.mapped(), image.pixels.size() * sizeof(float));
}

}  // namespace glint_vk
