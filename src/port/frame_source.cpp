// A port's frame: glint's inputs and walks, the port's points and projectors (see the header).
#include "glint/port/frame_source.h"

#include "glint/port/projector.h"

namespace glint::port {

FrameSource::FrameSource(const scene::Scene& scene, ThreadPool& pool)
    : scene_(scene), pool_(pool), prepared_(render::prepare_scene(scene, pool)) {}

FrameSource::~FrameSource() { highlight::recycle_projectors(&frame_.projectors, walks_); }

const Frame& FrameSource::frame(int frame, int width, int height) {
  highlight::recycle_projectors(&frame_.projectors, walks_);
  frame_.inputs = render::frame_inputs(scene_, prepared_, frame, width, height);
  if (scene_.highlights) {
    const render::HighlightResources& res = *prepared_.highlights;
    auto own_points = [&](const highlight::FrameLight& light, const highlight::ObjectEye& eye) {
      candidates_.clear();
      search_->find_candidates(light.light, eye, light.settings.points, candidates_);
      return highlight::finish_specular_points(prepared_.mesh, res.curvature, light.light, eye,
                                               light.settings.points, candidates_);
    };
    highlight::FrameHooks hooks;
    if (search_ != nullptr) hooks.find_points = own_points;
    hooks.make_projector = &make_projector;
    render::frame_projectors(frame_.inputs, prepared_, pool_, walks_, &frame_.projectors, nullptr,
                             hooks);
  }
  return frame_;
}

}  // namespace glint::port
