// ports/vk/vk_sync.h -- the Vulkan port's barriers (synchronization2) in one vocabulary.
//
// A Scope is one side of a dependency: the pipeline stages that must have finished (or may not
// start) and the memory accesses made available (or visible) there. Every change of an
// image's use is a transition: the layout it leaves, the layout it takes, the scope before and
// the scope after (docs/porting.md, the port author's checklist, item 6). Whole images only:
// the port's images have one level and one layer. No queue-family ownership transfers (one
// queue).
#pragma once

#include <vulkan/vulkan.h>

#include <initializer_list>

#include "vk/vk_memory.h"

namespace glint_vk {

struct Scope {
  VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

// A layout transition of the whole of `image`, ordered after `before` and before `after`.
VkImageMemoryBarrier2 transition(const Image& image, Scope before, Scope after, VkImageLayout from,
                                 VkImageLayout to);

// Records the image barriers in one vkCmdPipelineBarrier2.
void barrier(VkCommandBuffer cb, std::initializer_list<VkImageMemoryBarrier2> images);
// Records one global memory barrier: every access of `before` made visible to `after`.
void barrier(VkCommandBuffer cb, Scope before, Scope after);

}  // namespace glint_vk
