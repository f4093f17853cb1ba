// What every port refuses by name (see the header).
#include "glint/port/limits.h"

#include <string>

#include "glint/port/frame_source.h"

namespace glint::port {

void check_limits(const scene::Scene& scene, const ShaderLimits& limits, bool cpu_points) {
  const auto lacks = [&](const std::string& feature) {
    return Unsupported(scene.path.string() + ": the port does not support " + feature);
  };
  if (scene.lights.size() > size_t(limits.max_lights))
    throw lacks("more than " + std::to_string(limits.max_lights) + " lights");
  if (scene.material.ramp.thresholds.size() > size_t(limits.max_ramp_thresholds))
    throw lacks("a cartoon ramp of more than " + std::to_string(limits.max_ramp_thresholds) +
                " thresholds");
  if (!scene.highlights) return;
  switch (scene.highlights->blend) {
    case raster::BlendMode::kPremultipliedOver:
    case raster::BlendMode::kAdd:
      break;
    case raster::BlendMode::kReplace:
      throw lacks("highlights blended by replacing");
  }
  if (cpu_points) return;
  const highlight::SpecularPointOptions& points = scene.highlights->settings.points;
  switch (points.solve) {
    case highlight::SpecularSolve::kLinear:
      break;
    case highlight::SpecularSolve::kExact:
      throw lacks("\"solve\": \"exact\" in its point search (--cpu-points uses glint's)");
  }
  if (points.ridges) throw lacks("ridges in its point search (--cpu-points uses glint's)");
}

}  // namespace glint::port
