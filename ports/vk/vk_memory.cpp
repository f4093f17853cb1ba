// ports/vk/vk_memory.cpp -- buffers, images, command buffers (see the header).
#include "vk/vk_memory.h"

#include <cstring>
#include <utility>

#include "vk/vk_sync.h"

namespace glint_vk {
namespace {

VkDeviceMemory allocate(VulkanContext& vk, const VkMemoryRequirements& need,
                        VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                        uint32_t* type_out) {
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = need.size;
  info.memoryTypeIndex = vk.memory_type(need.memoryTypeBits, required, preferred);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  vk.ok(vkAllocateMemory(vk.device(), &info, nullptr, &memory), "allocating memory");
  if (type_out != nullptr) *type_out = info.memoryTypeIndex;
  return memory;
}

// A buffer and its memory, bound; `mapped` set when the memory is host-visible.
void make_buffer(VulkanContext& vk, VkDeviceSize bytes, VkBufferUsageFlags usage,
                 VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred, VkBuffer* buffer,
                 VkDeviceMemory* memory, void** mapped, bool* coherent) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = bytes;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  vk.ok(vkCreateBuffer(vk.device(), &info, nullptr, buffer), "creating a buffer");
  VkMemoryRequirements need;
  vkGetBufferMemoryRequirements(vk.device(), *buffer, &need);
  uint32_t type = 0;
  *memory = allocate(vk, need, required, preferred, &type);
  vk.ok(vkBindBufferMemory(vk.device(), *buffer, *memory, 0), "binding a buffer's memory");
  const VkMemoryPropertyFlags flags = vk.memory_flags(type);
  *coherent = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
  *mapped = nullptr;
  if (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
    vk.ok(vkMapMemory(vk.device(), *memory, 0, VK_WHOLE_SIZE, 0, mapped), "mapping memory");
}

}  // namespace

Buffer Buffer::host(VulkanContext& vk, VkDeviceSize bytes, VkBufferUsageFlags usage) {
  Buffer b;
  b.device_ = vk.device();
  b.size_ = bytes;
  make_buffer(vk, bytes, usage, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
              VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, &b.buffer_, &b.memory_, &b.mapped_,
              &b.coherent_);
  return b;
}

Buffer Buffer::device_local(VulkanContext& vk, const void* data, VkDeviceSize bytes,
                            VkBufferUsageFlags usage) {
  Buffer b;
  b.device_ = vk.device();
  b.size_ = bytes;
  make_buffer(vk, bytes, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
              VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, &b.buffer_,
              &b.memory_, &b.mapped_, &b.coherent_);
  if (b.mapped_ != nullptr) {  // device-local and host-visible: no staging copy
    std::memcpy(b.mapped_, data, bytes);
    b.flush();
    return b;
  }
  Buffer staging = Buffer::host(vk, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  std::memcpy(staging.mapped(), data, bytes);
  staging.flush();
  Commands commands(vk);
  VkCommandBuffer cb = commands.begin();
  const VkBufferCopy region{0, 0, bytes};
  vkCmdCopyBuffer(cb, staging.handle(), b.buffer_, 1, &region);
  // The copy before any later use (vertex input, index reads, shader reads): the queue's
  // next submissions wait for it through this barrier's second scope.
  barrier(cb, {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
          {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT});
  commands.submit_and_wait("uploading a buffer");
  return b;
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this == &o) return *this;
  reset();
  device_ = std::exchange(o.device_, VK_NULL_HANDLE);
  buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
  memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
  size_ = std::exchange(o.size_, 0);
  mapped_ = std::exchange(o.mapped_, nullptr);
  coherent_ = o.coherent_;
  return *this;
}

void Buffer::reset() {
  if (device_ == VK_NULL_HANDLE) return;
  if (buffer_ != VK_NULL_HANDLE) vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_ != VK_NULL_HANDLE) vkFreeMemory(device_, memory_, nullptr);  // unmaps
  device_ = VK_NULL_HANDLE;
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
  size_ = 0;
}

void Buffer::flush() {
  if (coherent_ || mapped_ == nullptr) return;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = memory_;
  range.size = VK_WHOLE_SIZE;
  vkFlushMappedMemoryRanges(device_, 1, &range);
}

void Buffer::invalidate() {
  if (coherent_ || mapped_ == nullptr) return;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = memory_;
  range.size = VK_WHOLE_SIZE;
  vkInvalidateMappedMemoryRanges(device_, 1, &range);
}

Image::Image(VulkanContext& vk, uint32_t width, uint32_t height, VkFormat format,
             VkImageUsageFlags usage, VkImageAspectFlags aspect)
    : device_(vk.device()), width_(width), height_(height), aspect_(aspect) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  vk.ok(vkCreateImage(device_, &info, nullptr, &image_), "creating an image");
  VkMemoryRequirements need;
  vkGetImageMemoryRequirements(device_, image_, &need);
  memory_ = allocate(vk, need, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, nullptr);
  vk.ok(vkBindImageMemory(device_, image_, memory_, 0), "binding an image's memory");
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = image_;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {aspect, 0, 1, 0, 1};
  vk.ok(vkCreateImageView(device_, &view, nullptr, &view_), "creating an image view");
}

Image& Image::operator=(Image&& o) noexcept {
  if (this == &o) return *this;
  reset();
  device_ = std::exchange(o.device_, VK_NULL_HANDLE);
  image_ = std::exchange(o.image_, VK_NULL_HANDLE);
  view_ = std::exchange(o.view_, VK_NULL_HANDLE);
  memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
  width_ = std::exchange(o.width_, 0);
  height_ = std::exchange(o.height_, 0);
  aspect_ = o.aspect_;
  return *this;
}

void Image::reset() {
  if (device_ == VK_NULL_HANDLE) return;
  if (view_ != VK_NULL_HANDLE) vkDestroyImageView(device_, view_, nullptr);
  if (image_ != VK_NULL_HANDLE) vkDestroyImage(device_, image_, nullptr);
  if (memory_ != VK_NULL_HANDLE) vkFreeMemory(device_, memory_, nullptr);
  device_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  view_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
}

namespace {

void write_one(VkDevice device, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
               const VkDescriptorBufferInfo* buffer, const VkDescriptorImageInfo* image) {
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pBufferInfo = buffer;
  write.pImageInfo = image;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace

void write_descriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                      const Buffer& buffer) {
  const VkDescriptorBufferInfo info{buffer.handle(), 0, VK_WHOLE_SIZE};
  write_one(device, set, binding, type, &info, nullptr);
}

void write_descriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, VkSampler sampler,
                      VkImageView view, VkImageLayout layout) {
  const VkDescriptorImageInfo info{sampler, view, layout};
  write_one(device, set, binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr, &info);
}

Commands::Commands(VulkanContext& vk) : vk_(vk) {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = vk.command_pool();
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  vk.ok(vkAllocateCommandBuffers(vk.device(), &info, &commands_), "allocating a command buffer");
}

Commands::~Commands() { vkFreeCommandBuffers(vk_.device(), vk_.command_pool(), 1, &commands_); }

VkCommandBuffer Commands::begin() {
  vk_.ok(vkResetCommandBuffer(commands_, 0), "resetting a command buffer");
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vk_.ok(vkBeginCommandBuffer(commands_, &info), "beginning a command buffer");
  return commands_;
}

void Commands::submit_and_wait(const char* what) {
  vk_.ok(vkEndCommandBuffer(commands_), what);
  vk_.submit_and_wait(commands_, what);
}

}  // namespace glint_vk
