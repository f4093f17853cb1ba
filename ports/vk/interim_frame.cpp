// ports/vk/interim_frame.cpp -- INTERIM (see the header): the frame's CPU side.
#include "vk/interim_frame.h"

#include <algorithm>
#include <array>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "glint/curvature/line_field.h"
#include "glint/port/projector.h"
#include "glint/render/camera.h"

namespace glint_vk {

glint::highlight::ProjectorParams light_projector_params(
    const glint::scene::Scene& scene, const glint::render::PreparedScene& prepared, size_t light) {
  using RadiusBound = glint::scene::HighlightDesc::RadiusBound;
  const glint::scene::HighlightDesc& desc = *scene.highlights;
  glint::highlight::ProjectorParams p = desc.settings.projector;
  if (desc.light_projector[light]) p = *desc.light_projector[light];
  switch (desc.radius_bound) {
    case RadiusBound::kMesh:
      p.radius_bound = prepared.highlights->mesh_radius;
      break;
    case RadiusBound::kBall:
      p.radius_bound = prepared.highlights->curvature.radius_used;
      break;
    case RadiusBound::kGiven:
      break;
  }
  return p;
}

glm::dmat4 projector_clip_from_object(const glint::highlight::SpecularPoint& point,
                                      const glint::highlight::ProjectorParams& params) {
  return glint::port::projector_clip_from_object(point, params);
}

namespace {

double mean_edge_length(const glint::mesh::TriangleMesh& mesh, int32_t t) {
  const auto& tri = mesh.triangles[size_t(t)];
  const glm::dvec3 &a = mesh.positions[size_t(tri[0])], &b = mesh.positions[size_t(tri[1])],
                   &c = mesh.positions[size_t(tri[2])];
  return (glm::distance(a, b) + glm::distance(b, c) + glm::distance(c, a)) / 3.0;
}

bool share_vertex(const std::array<int32_t, 3>& s, const std::array<int32_t, 3>& t) {
  return std::any_of(s.begin(), s.end(),
                     [&](int32_t a) { return std::find(t.begin(), t.end(), a) != t.end(); });
}

}  // namespace

std::vector<glint::highlight::SpecularPoint> finish_points(
    const glint::mesh::TriangleMesh& mesh, const glint::highlight::PrincipalFrames& frames,
    const glint::highlight::ObjectLight& light, const glint::highlight::ObjectEye& eye,
    const glint::highlight::SpecularPointOptions& options,
    const std::vector<Candidate>& candidates) {
  using glint::highlight::SpecularPoint;
  std::vector<SpecularPoint> kept;
  for (const Candidate& c : candidates) {
    SpecularPoint p;
    p.triangle = c.triangle;
    p.alpha = c.alpha;
    p.beta = c.beta;
    p.gamma = 1.0 - p.alpha - p.beta;
    p.relative_residual = c.relative_residual;
    const auto& tri = mesh.triangles[size_t(c.triangle)];
    p.position = p.alpha * mesh.positions[size_t(tri[0])] +
                 p.beta * mesh.positions[size_t(tri[1])] + p.gamma * mesh.positions[size_t(tri[2])];
    const auto near = std::find_if(kept.begin(), kept.end(), [&](const SpecularPoint& q) {
      return share_vertex(mesh.triangles[size_t(q.triangle)], tri) &&
             glm::distance(q.position, p.position) <=
                 options.merge_tolerance * 0.5 *
                     (mean_edge_length(mesh, c.triangle) + mean_edge_length(mesh, q.triangle));
    });
    if (near != kept.end())
      ++near->merged;
    else
      kept.push_back(p);
  }
  std::vector<SpecularPoint> points;
  for (SpecularPoint& p : kept) {
    const auto& tri = mesh.triangles[size_t(p.triangle)];
    const double w[3] = {p.alpha, p.beta, p.gamma};
    glm::dvec3 n(0.0), dirs[3];
    double kmax = 0, kmin = 0;
    for (int k = 0; k < 3; ++k) {
      const size_t v = size_t(tri[size_t(k)]);
      n += w[k] * mesh.normals[v];
      kmax += w[k] * frames.kappa_max[v];
      kmin += w[k] * frames.kappa_min[v];
      dirs[k] = frames.e_max[v];
    }
    if (!(glm::length(n) > 1e-12)) continue;
    n = glm::normalize(n);
    glm::dvec3 e = glint::curvature::average_tangent_directions(dirs, w, n);
    if (e == glm::dvec3(0.0)) {  // undefined: the heaviest vertex's, projected
      const int k = (w[0] >= w[1] && w[0] >= w[2]) ? 0 : (w[1] >= w[2] ? 1 : 2);
      e = glm::normalize(dirs[k] - glm::dot(dirs[k], n) * n);
    }
    p.normal = n;
    p.e_max = e;
    p.e_min = glm::cross(n, e);
    p.kappa_max = std::max(kmax, kmin);
    p.kappa_min = std::min(kmax, kmin);
    const glm::dvec3 v = glint::highlight::to_eye(eye, p.position),
                     l = glint::highlight::to_light(light, p.position);
    if (!(glm::dot(p.normal, v) > 0) || !(glm::dot(p.normal, l) > 0)) continue;
    p.halfway = glint::highlight::halfway_at(light, eye, p.position);
    p.n_dot_h = glm::dot(p.normal, p.halfway);
    points.push_back(p);
  }
  return points;
}

FrameSource::FrameSource(const glint::scene::Scene& scene)
    : scene_(scene), pool(0), prepared(glint::render::prepare_scene(scene, pool)) {}

FrameSource::~FrameSource() { glint::highlight::recycle_projectors(&out_, walks_); }

const std::vector<glint::highlight::HighlightProjector>& FrameSource::frame(int frame) {
  using namespace glint;
  highlight::recycle_projectors(&out_, walks_);
  if (!scene_.highlights) return out_;
  const scene::HighlightDesc& desc = *scene_.highlights;
  const render::HighlightResources& res = *prepared.highlights;
  const glm::dmat4 object_from_world =
      glm::inverse(render::world_from_object(scene_.transform, scene_.animation, frame));
  const glm::dmat3 dir(object_from_world);
  const scene::CameraDesc& c = scene_.camera;
  highlight::FrameProjectorInput in;
  in.mesh = &prepared.mesh;
  in.adjacency = &res.adjacency;
  in.frames = &res.curvature;
  in.eye.orthographic = c.projection == scene::Projection::kOrthographic;
  in.eye.position = glm::dvec3(object_from_world * glm::dvec4(c.position, 1.0));
  in.eye.direction = glm::normalize(dir * glm::normalize(c.position - c.target));
  if (!desc.fallback_reference_given)
    in.camera_reference =
        glm::normalize(dir * glm::normalize(glm::cross(c.target - c.position, c.up)));
  in.one_per_region = desc.one_per_region;
  lights_.clear();
  for (size_t i = 0; i < scene_.lights.size(); ++i) {
    if (!desc.light_enabled[i]) continue;
    const shading::Light& l = scene_.lights[i];
    highlight::FrameLight fl;
    fl.index = int32_t(i);
    switch (l.kind) {
      case shading::LightKind::kPoint:
        fl.light.kind = highlight::LightKind::kPoint;
        fl.light.position = glm::dvec3(object_from_world * glm::dvec4(l.position, 1.0));
        break;
      case shading::LightKind::kDirectional:
        fl.light.kind = highlight::LightKind::kDirectional;
        fl.light.direction = glm::normalize(dir * l.direction);
        break;
    }
    fl.settings = desc.settings;
    fl.settings.projector = light_projector_params(scene_, prepared, i);
    lights_.push_back(fl);
  }
  in.lights = lights_;
  if (search_ == nullptr) {
    highlight::frame_projectors(in, pool, walks_, &out_);
    return out_;
  }
  // frame_projectors' steps, with the points from the port's search.
  for (const highlight::FrameLight& fl : lights_) {
    std::vector<highlight::SpecularPoint> points =
        finish_points(prepared.mesh, res.curvature, fl.light, in.eye, fl.settings.points,
                      search_->candidates(fl.light, in.eye, fl.settings.points));
    if (in.camera_reference)
      for (highlight::SpecularPoint& p : points)
        highlight::orient_by_camera(prepared.mesh, res.curvature, *in.camera_reference, p);
    const size_t first = out_.size();
    highlight::make_light_projectors(prepared.mesh, res.adjacency, points, fl.index, fl.settings,
                                     pool, walks_, &out_);
    if (in.one_per_region) highlight::keep_one_per_region(out_, first);
  }
  return out_;
}

}  // namespace glint_vk
