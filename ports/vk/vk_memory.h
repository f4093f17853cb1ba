// ports/vk/vk_memory.h -- buffers and images with their own memory, for the Vulkan port.
//
// One allocation per object: the port makes a dozen of them per scene, far below any
// device's maxMemoryAllocationCount, so a sub-allocator would add code and no speed.
//  - Buffer::host: host-visible memory, mapped for the buffer's life (uniforms, the
//    highlight indices of each frame, read-back). Writes before a submission and reads after
//    its fence need no flush or invalidate when the memory is HOST_COHERENT; flush() and
//    invalidate() do it when it is not.
//  - Buffer::device_local: device-local memory filled once from host data through a staging
//    buffer and a copy, or directly when the device-local type is also host-visible (lavapipe,
//    integrated GPUs, resizable BAR).
//  - Image: a 2D image of one mip level and layer, optimal tiling, device-local, with one view
//    of its whole extent. Its layout is the caller's business: every transition is recorded
//    by the caller's barriers (ports/vk/vk_renderer.cpp), none here.
// Each object is move-only and destroys what it made; none outlives the VulkanContext.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>

#include "vk/vk_context.h"

namespace glint_vk {

class Buffer {
 public:
  Buffer() = default;
  static Buffer host(VulkanContext& vk, VkDeviceSize bytes, VkBufferUsageFlags usage);
  static Buffer device_local(VulkanContext& vk, const void* data, VkDeviceSize bytes,
                             VkBufferUsageFlags usage);
  ~Buffer() { reset(); }
  Buffer(Buffer&& o) noexcept { *this = static_cast<Buffer&&>(o); }
  Buffer& operator=(Buffer&& o) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }  // host buffers only
  void flush();                             // host writes -> device (non-coherent memory)
  void invalidate();                        // device writes -> host (non-coherent memory)

 private:
  void reset();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
  bool coherent_ = true;
};

class Image {
 public:
  Image() = default;
  Image(VulkanContext& vk, uint32_t width, uint32_t height, VkFormat format,
        VkImageUsageFlags usage, VkImageAspectFlags aspect);
  ~Image() { reset(); }
  Image(Image&& o) noexcept { *this = static_cast<Image&&>(o); }
  Image& operator=(Image&& o) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  VkImageAspectFlags aspect() const { return aspect_; }

 private:
  void reset();
  VkDevice device_ = VK_NULL_HANDLE;
  VkImage image_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  uint32_t width_ = 0, height_ = 0;
  VkImageAspectFlags aspect_ = 0;
};

// Points binding `binding` of `set` at the whole of `buffer` (a uniform or storage buffer
// descriptor), or at `view` sampled by `sampler` in `layout` (a combined image sampler).
void write_descriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                      const Buffer& buffer);
void write_descriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, VkSampler sampler,
                      VkImageView view, VkImageLayout layout);

// A primary command buffer from the context's pool, freed with the object; begin() resets and
// begins it for one submission.
class Commands {
 public:
  explicit Commands(VulkanContext& vk);
  ~Commands();
  Commands(const Commands&) = delete;
  Commands& operator=(const Commands&) = delete;
  VkCommandBuffer begin();
  // Ends recording, submits and waits (VulkanContext::submit_and_wait).
  void submit_and_wait(const char* what);

 private:
  VulkanContext& vk_;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
};

}  // namespace glint_vk
