// ports/vk/vk_points.cpp -- the compute-shader point search (see the header).
#include "vk/vk_points.h"

#include "vk/spirv.h"
#include "vk/vk_sync.h"

namespace glint_vk {

namespace {
constexpr uint32_t kGroup = 64;  // points.comp's local size
}  // namespace

VkPointSearch::VkPointSearch(VulkanContext& vk, const Buffer& vertices, const Buffer& indices,
                             int32_t triangle_count)
    : DevicePointSearch(triangle_count), vk_(vk), commands_(vk) {
  results_ = Buffer::host(vk, VkDeviceSize(triangle_count) * sizeof(glm::vec4),
                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

  const VkDevice d = vk.device();
  VkDescriptorSetLayoutBinding bindings[3];
  for (uint32_t b = 0; b < 3; ++b)
    bindings[b] = {b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = 3;
  set_info.pBindings = bindings;
  vk.ok(vkCreateDescriptorSetLayout(d, &set_info, nullptr, &set_layout_), "the search's set");
  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0,
                                 sizeof(glint::port::SearchUniforms)};
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = 1;
  layout.pSetLayouts = &set_layout_;
  layout.pushConstantRangeCount = 1;
  layout.pPushConstantRanges = &push;
  vk.ok(vkCreatePipelineLayout(d, &layout, nullptr, &layout_), "the search's layout");

  const std::span<const uint32_t> words = spirv(Shader::kPointsComp);
  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = words.size_bytes();
  module_info.pCode = words.data();
  VkShaderModule module = VK_NULL_HANDLE;
  vk.ok(vkCreateShaderModule(d, &module_info, nullptr, &module), "points.comp");
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                nullptr,
                0,
                VK_SHADER_STAGE_COMPUTE_BIT,
                module,
                "main",
                nullptr};
  info.layout = layout_;
  const VkResult r = vkCreateComputePipelines(d, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
  vkDestroyShaderModule(d, module, nullptr);
  vk.ok(r, "the search's pipeline");

  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.maxSets = 1;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  vk.ok(vkCreateDescriptorPool(d, &pool, nullptr, &pool_), "the search's descriptor pool");
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &set_layout_;
  vk.ok(vkAllocateDescriptorSets(d, &alloc, &set_), "the search's descriptor set");
  const Buffer* buffers[3] = {&vertices, &indices, &results_};
  for (uint32_t b = 0; b < 3; ++b)
    write_descriptor(d, set_, b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, *buffers[b]);
  vk.check("setting up the point search");
}

VkPointSearch::~VkPointSearch() {
  const VkDevice d = vk_.device();
  vkDeviceWaitIdle(d);
  vkDestroyPipeline(d, pipeline_, nullptr);
  vkDestroyPipelineLayout(d, layout_, nullptr);
  vkDestroyDescriptorPool(d, pool_, nullptr);
  vkDestroyDescriptorSetLayout(d, set_layout_, nullptr);
}

const glm::vec4* VkPointSearch::dispatch(const glint::port::SearchUniforms& search) {
  VkCommandBuffer cb = commands_.begin();
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
  vkCmdPushConstants(cb, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof search, &search);
  vkCmdDispatch(cb, (uint32_t(triangle_count()) + kGroup - 1) / kGroup, 1, 1);
  // The results made available to the host before the fence (and the next dispatch's writes
  // ordered after this one's host reads by the fence wait itself).
  barrier(cb, {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT},
          {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT});
  commands_.submit_and_wait("the point-search dispatch");
  results_.invalidate();
  return static_cast<const glm::vec4*>(results_.mapped());
}

}  // namespace glint_vk
