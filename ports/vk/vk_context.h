// ports/vk/vk_context.h -- a headless Vulkan 1.3 device for the Vulkan port: instance,
// validation, one physical device, one queue, one-shot submissions.
//
// No surface and no swapchain: the port renders into images of its own and reads them back.
// The device is Mesa's lavapipe (VK_PHYSICAL_DEVICE_TYPE_CPU) by default, here and in CI;
// DeviceChoice::kGpu takes the first device that is not a CPU (`glint-vk --gpu`).
//
// Validation: with `validation` set (the default of every glint-vk command but `bench`'s
// timings), the instance enables VK_LAYER_KHRONOS_validation with synchronization
// validation, and a VK_EXT_debug_utils messenger (also chained into instance creation, so
// that vkCreateInstance and vkDestroyInstance are watched too) records every message of
// severity WARNING or ERROR, of any type. check("what") throws VkFailure naming the first
// recorded message, so that a run with any validation message fails (exit 1) instead of
// writing an image. A requested layer that is not installed is VkUnavailable, never a
// silent run without it.
//
// Errors: a missing loader, ICD, device or Vulkan 1.3 is VkUnavailable (exit 1, "no usable
// Vulkan"); a failed call or a validation message is VkFailure (exit 1).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace glint_vk {

struct VkUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct VkFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class DeviceChoice { kCpu, kGpu };

struct ContextOptions {
  DeviceChoice device = DeviceChoice::kCpu;
  bool validation = true;
};

class VulkanContext {
 public:
  explicit VulkanContext(const ContextOptions& options);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  VkDevice device() const { return device_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  VkCommandPool command_pool() const { return pool_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  // "llvmpipe (LLVM 15.0.6, 256 bits), Vulkan 1.3.230, Mesa 22.3.6 (LLVM 15.0.6)"
  std::string description() const;
  bool validation() const { return validation_; }

  // Throws VkFailure when `result` is not VK_SUCCESS, or when the validation layer
  // reported anything since the last check; `what` names the step.
  void ok(VkResult result, const char* what);
  void check(const char* what) { ok(VK_SUCCESS, what); }

  // The index of a memory type allowed by `type_bits` that has every flag of `required`,
  // preferring one that also has `preferred`; throws VkFailure when none has `required`.
  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                       VkMemoryPropertyFlags preferred = 0) const;
  VkMemoryPropertyFlags memory_flags(uint32_t type) const;

  // Destroys the device and the instance and throws VkFailure when the validation layer
  // reported anything on the way (objects left alive, say). Call it after every object made
  // on the device is gone and before the run's outputs are committed; the destructor does
  // the same without the check.
  void close();

  // Submits `commands` (recorded, ended) on the queue and waits for it to finish.
  void submit_and_wait(VkCommandBuffer commands, const char* what);

  // Features of `format` with optimal tiling that the port needs; throws VkUnavailable
  // naming the format and `purpose` when one is missing (a real GPU may lack linear
  // filtering or blending of 32-bit float formats, which lavapipe has).
  void require_format(VkFormat format, VkFormatFeatureFlags features, const char* purpose) const;

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* self);
  void create_instance(const ContextOptions& options);
  void pick_device(DeviceChoice choice);
  void create_device();
  void release();

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  std::string driver_info_;
  bool validation_ = false;
  std::vector<std::string> messages_;  // recorded by on_message, cleared by ok()
};

}  // namespace glint_vk
