// glint-vk -- the Vulkan 1.3 port of glint's renderer (headless, SPIR-V), the second port that
// `glint port check` judges against glint's goldens (docs/porting.md, "The Vulkan port"). Its
// command line, frame loop, outputs and exit codes are every port's (port/command_line.h);
// this file names the device: Mesa's lavapipe by default, the first non-CPU Vulkan 1.3 device
// with --gpu (vk/vk_context.h), drawn by vk/vk_renderer.h.
//
// Validation: the Khronos layer with synchronization validation, any message of it failing
// the run, is on unless the environment says GLINT_VK_VALIDATION=off (tools/port_timing.sh
// times without it). The device is closed, and what the layer says on the way out checked,
// before the run's outputs are committed (Device::finish).
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "glint/port/command_line.h"
#include "vk/vk_context.h"
#include "vk/vk_renderer.h"

namespace {

bool validation_wanted() {
  const char* v = std::getenv("GLINT_VK_VALIDATION");
  return v == nullptr || std::strcmp(v, "off") != 0;
}

class VulkanDevice final : public glint::port::Device {
 public:
  explicit VulkanDevice(const glint_vk::ContextOptions& options) : vk_(options) {}
  std::string description() const override { return vk_.description(); }
  std::unique_ptr<glint::port::SceneRenderer> renderer(
      const glint::port::FrameSource& source) override {
    return std::make_unique<glint_vk::VkRenderer>(vk_, source);
  }
  void finish() override { vk_.close(); }

 private:
  glint_vk::VulkanContext vk_;
};

std::unique_ptr<glint::port::Device> open_device(bool gpu) {
  glint_vk::ContextOptions options;
  options.device = gpu ? glint_vk::DeviceChoice::kGpu : glint_vk::DeviceChoice::kCpu;
  options.validation = validation_wanted();
  try {
    return std::make_unique<VulkanDevice>(options);
  } catch (const glint_vk::VkUnavailable& e) {
    throw glint::port::DeviceUnavailable(e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const glint::port::Port port{"glint-vk", nullptr, &open_device};
  return glint::port::port_main(argc, argv, port);
}
