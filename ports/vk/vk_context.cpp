// ports/vk/vk_context.cpp -- instance, validation messenger, device (see the header).
#include "vk/vk_context.h"

#include <cstring>
#include <string>
#include <vector>

namespace glint_vk {
namespace {

const char* const kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string result_name(VkResult r) {
  switch (r) {
    case VK_SUCCESS:
      return "VK_SUCCESS";
    case VK_NOT_READY:
      return "VK_NOT_READY";
    case VK_TIMEOUT:
      return "VK_TIMEOUT";
    case VK_ERROR_OUT_OF_HOST_MEMORY:
      return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
      return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_INITIALIZATION_FAILED:
      return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_DEVICE_LOST:
      return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_MEMORY_MAP_FAILED:
      return "VK_ERROR_MEMORY_MAP_FAILED";
    case VK_ERROR_LAYER_NOT_PRESENT:
      return "VK_ERROR_LAYER_NOT_PRESENT";
    case VK_ERROR_EXTENSION_NOT_PRESENT:
      return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case VK_ERROR_FEATURE_NOT_PRESENT:
      return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INCOMPATIBLE_DRIVER:
      return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case VK_ERROR_FORMAT_NOT_SUPPORTED:
      return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    default:
      return "VkResult " + std::to_string(int(r));
  }
}

bool has_layer(const char* name) {
  uint32_t n = 0;
  if (vkEnumerateInstanceLayerProperties(&n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (const VkLayerProperties& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

bool has_instance_extension(const char* layer, const char* name) {
  uint32_t n = 0;
  if (vkEnumerateInstanceExtensionProperties(layer, &n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> extensions(n);
  vkEnumerateInstanceExtensionProperties(layer, &n, extensions.data());
  for (const VkExtensionProperties& e : extensions)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

std::string version_string(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
         "." + std::to_string(VK_API_VERSION_PATCH(v));
}

}  // namespace

VKAPI_ATTR VkBool32 VKAPI_CALL VulkanContext::on_message(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
  std::string kind = (types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT)    ? "validation"
                     : (types & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT) ? "performance"
                                                                                 : "general";
  kind += severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? " error" : " warning";
  std::string text = "Vulkan " + kind;
  if (data->pMessageIdName != nullptr) text += std::string(" [") + data->pMessageIdName + "]";
  text += std::string(": ") + (data->pMessage != nullptr ? data->pMessage : "");
  static_cast<VulkanContext*>(self)->messages_.push_back(text);
  return VK_FALSE;  // the call goes on; check() fails the run
}

VulkanContext::VulkanContext(const ContextOptions& options) {
  try {
    create_instance(options);
    pick_device(options.device);
    create_device();
  } catch (...) {
    release();
    throw;
  }
}

VulkanContext::~VulkanContext() { release(); }

void VulkanContext::release() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    if (fence_ != VK_NULL_HANDLE) vkDestroyFence(device_, fence_, nullptr);
    if (pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (messenger_ != VK_NULL_HANDLE) {
    const auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy != nullptr) destroy(instance_, messenger_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
  device_ = VK_NULL_HANDLE;
  fence_ = VK_NULL_HANDLE;
  pool_ = VK_NULL_HANDLE;
  messenger_ = VK_NULL_HANDLE;
  instance_ = VK_NULL_HANDLE;
}

void VulkanContext::close() {
  release();
  check("closing the device");
}

void VulkanContext::create_instance(const ContextOptions& options) {
  uint32_t loader_version = 0;
  if (vkEnumerateInstanceVersion(&loader_version) != VK_SUCCESS ||
      loader_version < VK_API_VERSION_1_3)
    throw VkUnavailable("the Vulkan loader is older than 1.3 (" + version_string(loader_version) +
                        ")");
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "glint-vk";
  app.apiVersion = VK_API_VERSION_1_3;

  std::vector<const char*> layers, extensions;
  VkDebugUtilsMessengerCreateInfoEXT messenger{
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger.pfnUserCallback = &VulkanContext::on_message;
  messenger.pUserData = this;
  // Synchronization validation is off in the layer's default set; a missing or wrong
  // barrier is what it finds (docs/porting.md, the port author's checklist).
  const VkValidationFeatureEnableEXT enables[] = {
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  features.pNext = &messenger;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  if (options.validation) {
    if (!has_layer(kValidationLayer))
      throw VkUnavailable(std::string(kValidationLayer) +
                          " is not installed (Debian: vulkan-validationlayers); "
                          "--no-validation runs without it");
    if (!has_instance_extension(kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME))
      throw VkUnavailable(std::string(kValidationLayer) + " lacks " +
                          VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    info.pNext = &features;
  }
  info.enabledLayerCount = uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  const VkResult r = vkCreateInstance(&info, nullptr, &instance_);
  if (r != VK_SUCCESS)
    throw VkUnavailable("vkCreateInstance failed (" + result_name(r) +
                        "): no Vulkan driver? (Debian: mesa-vulkan-drivers)");
  validation_ = options.validation;
  if (options.validation) {
    const auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create == nullptr) throw VkUnavailable("vkCreateDebugUtilsMessengerEXT is missing");
    messenger.pNext = nullptr;
    ok(create(instance_, &messenger, nullptr, &messenger_), "creating the debug messenger");
  }
}

void VulkanContext::pick_device(DeviceChoice choice) {
  uint32_t n = 0;
  ok(vkEnumeratePhysicalDevices(instance_, &n, nullptr), "listing the devices");
  std::vector<VkPhysicalDevice> devices(n);
  ok(vkEnumeratePhysicalDevices(instance_, &n, devices.data()), "listing the devices");
  std::string seen;
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    seen += std::string(seen.empty() ? "" : ", ") + p.deviceName;
    const bool cpu = p.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    if (cpu != (choice == DeviceChoice::kCpu)) continue;
    if (p.apiVersion < VK_API_VERSION_1_3) continue;
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d, &families, nullptr);
    std::vector<VkQueueFamilyProperties> props(families);
    vkGetPhysicalDeviceQueueFamilyProperties(d, &families, props.data());
    for (uint32_t f = 0; f < families; ++f) {
      const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
      if ((props[f].queueFlags & need) != need) continue;
      physical_ = d;
      queue_family_ = f;
      properties_ = p;
      vkGetPhysicalDeviceMemoryProperties(d, &memory_);
      return;
    }
  }
  throw VkUnavailable(
      std::string("no Vulkan 1.3 ") +
      (choice == DeviceChoice::kCpu ? "CPU device (lavapipe" : "GPU (") +
      " with a graphics and compute queue) among: " + (seen.empty() ? "none" : seen));
}

void VulkanContext::create_device() {
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  have.pNext = &v13;
  vkGetPhysicalDeviceFeatures2(physical_, &have);
  // maintenance4: glslc's SPIR-V 1.6 gives compute shaders their local size by LocalSizeId,
  // which needs it (VUID-RuntimeSpirv-LocalSizeId-06434); every 1.3 device has it.
  if (!v13.synchronization2 || !v13.maintenance4)
    throw VkUnavailable(std::string(properties_.deviceName) +
                        " lacks synchronization2 or maintenance4");
  VkPhysicalDeviceVulkan13Features want13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  want13.synchronization2 = VK_TRUE;
  want13.maintenance4 = VK_TRUE;
  VkPhysicalDeviceFeatures2 want{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  want.pNext = &want13;

  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props2.pNext = &driver;
  vkGetPhysicalDeviceProperties2(physical_, &props2);
  driver_info_ = driver.driverInfo;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = queue_family_;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &want;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  ok(vkCreateDevice(physical_, &info, nullptr, &device_), "creating the device");
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = queue_family_;
  ok(vkCreateCommandPool(device_, &pool, nullptr, &pool_), "creating the command pool");
  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  ok(vkCreateFence(device_, &fence, nullptr, &fence_), "creating the fence");
}

std::string VulkanContext::description() const {
  return std::string(properties_.deviceName) + ", Vulkan " +
         version_string(properties_.apiVersion) +
         (driver_info_.empty() ? "" : ", " + driver_info_) +
         (validation_ ? ", validation on" : ", validation off");
}

void VulkanContext::ok(VkResult result, const char* what) {
  if (result == VK_SUCCESS && messages_.empty()) return;
  std::string text = std::string(what) + ": ";
  if (result != VK_SUCCESS) text += result_name(result);
  if (!messages_.empty()) {
    text += (result != VK_SUCCESS ? "; " : "") + messages_.front();
    if (messages_.size() > 1) text += " (and " + std::to_string(messages_.size() - 1) + " more)";
  }
  messages_.clear();
  throw VkFailure(text);
}

uint32_t VulkanContext::memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                                    VkMemoryPropertyFlags preferred) const {
  int fallback = -1;
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
    if (!(type_bits & (1u << i))) continue;
    const VkMemoryPropertyFlags f = memory_.memoryTypes[i].propertyFlags;
    if ((f & required) != required) continue;
    if ((f & preferred) == preferred) return i;
    if (fallback < 0) fallback = int(i);
  }
  if (fallback < 0) throw VkFailure("no memory type with the flags the port needs");
  return uint32_t(fallback);
}

VkMemoryPropertyFlags VulkanContext::memory_flags(uint32_t type) const {
  return memory_.memoryTypes[type].propertyFlags;
}

void VulkanContext::submit_and_wait(VkCommandBuffer commands, const char* what) {
  VkCommandBufferSubmitInfo cb{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cb.commandBuffer = commands;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cb;
  ok(vkQueueSubmit2(queue_, 1, &submit, fence_), what);
  ok(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX), what);
  ok(vkResetFences(device_, 1, &fence_), what);
}

void VulkanContext::require_format(VkFormat format, VkFormatFeatureFlags features,
                                   const char* purpose) const {
  VkFormatProperties p;
  vkGetPhysicalDeviceFormatProperties(physical_, format, &p);
  if ((p.optimalTilingFeatures & features) != features)
    throw VkUnavailable(std::string(properties_.deviceName) + " cannot use format " +
                        std::to_string(int(format)) + " for " + purpose);
}

}  // namespace glint_vk
