// ports/vk/vk_sync.cpp -- barriers (see the header).
#include "vk/vk_sync.h"

namespace glint_vk {

VkImageMemoryBarrier2 transition(const Image& image, Scope before, Scope after, VkImageLayout from,
                                 VkImageLayout to) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = before.stage;
  b.srcAccessMask = before.access;
  b.dstStageMask = after.stage;
  b.dstAccessMask = after.access;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image.handle();
  b.subresourceRange = {image.aspect(), 0, 1, 0, 1};
  return b;
}

void barrier(VkCommandBuffer cb, std::initializer_list<VkImageMemoryBarrier2> images) {
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = uint32_t(images.size());
  dep.pImageMemoryBarriers = images.begin();
  vkCmdPipelineBarrier2(cb, &dep);
}

void barrier(VkCommandBuffer cb, Scope before, Scope after) {
  VkMemoryBarrier2 m{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  m.srcStageMask = before.stage;
  m.srcAccessMask = before.access;
  m.dstStageMask = after.stage;
  m.dstAccessMask = after.access;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &m;
  vkCmdPipelineBarrier2(cb, &dep);
}

}  // namespace glint_vk
