// The traced footprint (issue 28, highlight/traced_footprint.h): the walks, their ends and the
// fitted ellipse on surfaces whose thresholded region is known in closed form. The footprint's
// IoU against the rendered mask is tests/render/traced_footprint_test.cpp.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "glint/highlight/projector_set.h"
#include "glint/highlight/traced_footprint.h"
#include "glint/mesh/adjacency.h"
#include "support.h"

using namespace glint;
using namespace glint::highlight;
using namespace glint::highlight::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

ProjectorParams traced_params(double threshold, int rays = 16) {
  ProjectorParams p;
  p.threshold = threshold;
  p.footprint = FootprintKind::kTraced;
  p.footprint_rays = rays;
  p.radius_bound = 10;
  return p;
}

// The single maximum specular point of `light` and `eye` on the mesh (exact frames).
SpecularPoint the_point(const mesh::ProceduralMesh& pm, const ObjectLight& light,
                        const ObjectEye& eye) {
  ThreadPool pool(1);
  const std::vector<SpecularPoint> points =
      find_specular_points(pm.mesh, frames_from_truth(pm), light, eye, {}, pool);
  REQUIRE(points.size() == 1);
  return points[0];
}

// A mesh lit by one light and seen by one eye, with its single maximum specular point.
struct Lit {
  Lit(mesh::ProceduralMesh pm_, const ObjectLight& light_, const ObjectEye& eye_)
      : pm(std::move(pm_)),
        adjacency(mesh::build_adjacency(pm.mesh)),
        light(light_),
        eye(eye_),
        point(the_point(pm, light, eye)) {}
  TracedFootprint trace(const ProjectorParams& params) const {
    return trace_footprint(pm.mesh, adjacency, point, light, eye, params);
  }
  mesh::ProceduralMesh pm;
  mesh::MeshAdjacency adjacency;
  ObjectLight light;
  ObjectEye eye;
  SpecularPoint point;
};

// The point's frame turned so that e_max is the tangent-plane projection of `towards`.
void aim_e_max(SpecularPoint& p, glm::dvec3 towards) {
  p.e_max = glm::normalize(towards - glm::dot(towards, p.normal) * p.normal);
  p.e_min = glm::cross(p.normal, p.e_max);
}

}  // namespace

TEST_CASE("traced footprint: a sphere's cap, as eq. 8 gives it (within 1 %), centred on p") {
  // On a sphere eq. 8 is exact: the region N.H >= s_t is a cap of half-angle acos(s_t), whose
  // orthographic footprint on the tangent plane is a circle of radius R sqrt(1 - s_t^2).
  const double R = 1.5;
  const Lit lit(sphere(R, 64, 32), directional({1, 2, 3}), orthographic({0, 0, 1}));
  const double edge = mean_edge(lit.pm.mesh);
  for (const double s_t : {0.8, 0.9, 0.95}) {
    const TracedFootprint t = lit.trace(traced_params(s_t));
    const double expected = R * std::sqrt(1 - s_t * s_t);
    CHECK(t.trace.fitted);
    for (int k = 0; k < t.trace.rays; ++k) {
      CHECK(t.trace.end[size_t(k)] == RayEnd::kThreshold);
      CHECK(t.trace.extent[size_t(k)] == doctest::Approx(expected).epsilon(0.01));
    }
    CHECK(t.footprint.half_max == doctest::Approx(expected).epsilon(0.01));
    CHECK(t.footprint.half_min == doctest::Approx(expected).epsilon(0.01));
    CHECK(std::hypot(t.footprint.offset_max, t.footprint.offset_min) < 0.02 * edge);
    MESSAGE("sphere s_t " << s_t << ": half " << t.footprint.half_max << " x "
                          << t.footprint.half_min << " (eq. 8: " << expected << "), offset "
                          << std::hypot(t.footprint.offset_max, t.footprint.offset_min) / edge
                          << " edges");
  }
}

TEST_CASE("traced footprint: an ellipsoid's region is off-centre, towards its flatter side") {
  // The maximum of N.H on the ellipsoid (1, 0.7, 0.5) lies where the curvature changes across
  // the region: eq. 8 centres its ellipse on p, the region is not centred there.
  const Lit lit(ellipsoid({1.0, 0.7, 0.5}, 96, 48), directional({0.4, 0.8, 0.5}),
                orthographic({0.3, 0.2, 1}));
  const TracedFootprint t = lit.trace(traced_params(0.9));
  CHECK(t.trace.fitted);
  const double edge = mean_edge(lit.pm.mesh);
  const double offset = std::hypot(t.footprint.offset_max, t.footprint.offset_min);
  CHECK(offset > 1.0 * edge);
  // The footprint's centre lies where the region's points are on average: the opposite
  // rays' extents differ by about twice the offset along each axis.
  const int K = t.trace.rays;
  const double along_max = t.trace.extent[0] - t.trace.extent[size_t(K / 2)];
  CHECK(along_max * t.footprint.offset_max > 0);
  MESSAGE("ellipsoid: offset " << offset / edge << " edges, half " << t.footprint.half_max << " x "
                               << t.footprint.half_min);
}

TEST_CASE("traced footprint: a walk that reaches the mesh's boundary stops there (open mesh)") {
  // The plane y = 0, 2 x 2, under a point light and a perspective eye: N.H is 0.73 or more
  // everywhere on it, so at s_t = 0.6 the whole plane is inside and every ray ends at the
  // boundary, at the distance from p to the square's edge along the ray (the plane is flat:
  // the section is a straight line). Eq. 8 (kappa = 0) would give r sqrt(1 - s_t^2) instead.
  const mesh::ProceduralMesh pm = plane(2.0, 10);
  const mesh::MeshAdjacency adjacency = mesh::build_adjacency(pm.mesh);
  ObjectLight light;
  light.kind = LightKind::kPoint;
  light.position = {0.3, 1, 0.2};
  ObjectEye eye;
  eye.position = {-0.4, 2, 0.1};
  SpecularPoint p = the_point(pm, light, eye);
  const TracedFootprint t =
      trace_footprint(pm.mesh, adjacency, p, light, eye, traced_params(0.6, 32));
  glm::dvec3 e_max = glm::normalize(p.e_max - glm::dot(p.e_max, p.normal) * p.normal);
  const glm::dvec3 e_min = glm::cross(p.normal, e_max);
  for (int k = 0; k < t.trace.rays; ++k) {
    // Eq. 8's ellipse is a circle here (kappa = 0 on both axes): rays evenly spaced in angle.
    const double theta = 2 * kPi * k / t.trace.rays;
    const glm::dvec3 d = std::cos(theta) * e_max + std::sin(theta) * e_min;
    double to_edge = 1e300;  // to the square |x| <= 1, |z| <= 1 along d
    for (int axis : {0, 2})
      if (d[axis] != 0)
        to_edge = std::min(to_edge, ((d[axis] > 0 ? 1.0 : -1.0) - p.position[axis]) / d[axis]);
    CHECK(t.trace.end[size_t(k)] == RayEnd::kBoundary);
    CHECK(t.trace.extent[size_t(k)] == doctest::Approx(to_edge).epsilon(1e-9));
  }
  CHECK(t.trace.fitted);
}

TEST_CASE("traced footprint: a walk goes on through a fold, where the section turns back") {
  // A strip |y| <= 1 whose profile in the xz plane runs forward to x = 2, back to x = 1.5
  // (rising) and forward again to its end at x = 3: every face faces the oblique eye, and the
  // render normals are all +z = H, so the whole strip is inside. The ray along +x from p =
  // (0.5, 0, 0) follows the section y = 0 through the fold, where x falls from 2 to 1.5, and
  // ends at the boundary with the reach, the largest s = x - 0.5: 2.5. (A walk that stopped
  // where the section turned back ended "stalled" at 1.5; on fig. 8's knot, whose coarse faces
  // turn far from the render normals, such ends jumped from frame to frame.)
  mesh::TriangleMesh m;
  const double xs[] = {0, 1, 2, 1.5, 3}, zs[] = {0, 0, 0, 0.5, 1};
  for (int c = 0; c < 5; ++c)
    for (double y : {-1.0, 1.0}) {
      m.positions.push_back({xs[c], y, zs[c]});
      m.normals.push_back({0, 0, 1});
    }
  for (int32_t c = 0; c < 4; ++c) {  // columns c, c + 1: vertices 2c (y -1), 2c + 1 (y +1)
    const int32_t a0 = 2 * c, a1 = 2 * c + 1, b0 = 2 * c + 2, b1 = 2 * c + 3;
    m.triangles.push_back({a0, b0, b1});
    m.triangles.push_back({a0, b1, a1});
  }
  const mesh::MeshAdjacency adjacency = mesh::build_adjacency(m);
  const glm::dvec3 v = glm::normalize(glm::dvec3(-1, 0, 0.2)), n{0, 0, 1};
  const ObjectLight light = directional(2 * glm::dot(n, v) * n - v);  // H = +z
  const ObjectEye eye = orthographic(v);
  SpecularPoint p;
  p.triangle = 0;  // (0,-1,0), (1,-1,0), (1,1,0): (0.5, 0, 0) = 0.5 a0 + 0.25 b0 + 0.25 b1
  p.alpha = 0.5;
  p.beta = p.gamma = 0.25;
  p.position = {0.5, 0, 0};
  p.normal = n;
  p.e_max = {1, 0, 0};
  p.e_min = {0, 1, 0};
  p.kappa_max = p.kappa_min = 1;
  const TracedFootprint t = trace_footprint(m, adjacency, p, light, eye, traced_params(0.9));
  CHECK(t.trace.end[0] == RayEnd::kBoundary);
  CHECK(t.trace.extent[0] == doctest::Approx(2.5));  // x = 3
  const size_t back = size_t(t.trace.rays / 2);      // along -x: the strip's start
  CHECK(t.trace.end[back] == RayEnd::kBoundary);
  CHECK(t.trace.extent[back] == doctest::Approx(0.5));
  CHECK(t.trace.fitted);
}

TEST_CASE("traced footprint: a region cut by the silhouette and by the terminator") {
  // Unit sphere, orthographic eye +z, light at 2 alpha from the eye in the xz plane, so H is
  // at alpha from the eye. Along the great circle through V and H, the silhouette (N.V = 0)
  // lies 90 - alpha beyond H (towards the light) and the terminator (N.L = 0) 90 - alpha
  // before it (towards the eye): a cap of half-angle acos(s_t) > 90 - alpha is cut on both
  // sides, at the tangent-plane distance sin(90 - alpha) = cos(alpha). The ray towards the
  // light ends at the silhouette (the first triangle facing away), the one towards the eye at
  // N.L = 0 (the mask's own edge: a threshold end). alpha = 85 degrees is the grazing case.
  const mesh::ProceduralMesh pm = sphere(1.0, 96, 48);
  const mesh::MeshAdjacency adjacency = mesh::build_adjacency(pm.mesh);
  const double edge = mean_edge(pm.mesh);
  for (const double alpha_deg : {50.0, 85.0}) {
    const double alpha = alpha_deg * kPi / 180;
    const ObjectLight light = directional({std::sin(2 * alpha), 0, std::cos(2 * alpha)});
    const ObjectEye eye = orthographic({0, 0, 1});
    SpecularPoint p = the_point(pm, light, eye);
    aim_e_max(p, {1, 0, 0});  // ray 0 towards the light, ray K/2 towards the eye
    const double s_t = std::cos(kPi / 2 - alpha) - 0.2;  // the cap reaches past both edges
    const TracedFootprint t =
        trace_footprint(pm.mesh, adjacency, p, light, eye, traced_params(s_t, 32));
    const int K = t.trace.rays;
    CAPTURE(alpha_deg);
    CHECK(t.trace.end[0] == RayEnd::kSilhouette);
    CHECK(t.trace.end[size_t(K / 2)] == RayEnd::kThreshold);
    CHECK(std::abs(t.trace.extent[0] - std::cos(alpha)) < edge);
    CHECK(std::abs(t.trace.extent[size_t(K / 2)] - std::cos(alpha)) < 0.1 * edge);
    CHECK(t.trace.fitted);
    CHECK((std::isfinite(t.footprint.half_max) && t.footprint.half_max > 0));
    CHECK((std::isfinite(t.footprint.half_min) && t.footprint.half_min > 0));
    // Cut on both sides along e_max, not across it: narrower along e_max.
    CHECK(t.footprint.half_max < t.footprint.half_min);
    MESSAGE("alpha " << alpha_deg << ": extents " << t.trace.extent[0] << " (silhouette), "
                     << t.trace.extent[size_t(K / 2)] << " (N.L = 0), cos alpha " << std::cos(alpha)
                     << ", edge " << edge);
  }
}

TEST_CASE("traced footprint: the scale controls scale the traced ellipse about p") {
  const Lit lit(ellipsoid({1.0, 0.7, 0.5}, 48, 24), directional({0.4, 0.8, 0.5}),
                orthographic({0.3, 0.2, 1}));
  ProjectorParams params = traced_params(0.9);
  const Footprint one = lit.trace(params).footprint;
  params.scale_max = 2;
  params.scale_min = 0.5;
  const Footprint two = lit.trace(params).footprint;
  CHECK(two.half_max == doctest::Approx(one.half_max / 2));
  CHECK(two.offset_max == doctest::Approx(one.offset_max / 2));
  CHECK(two.half_min == doctest::Approx(one.half_min * 2));
  CHECK(two.offset_min == doctest::Approx(one.offset_min * 2));
}

TEST_CASE("traced footprint: where the point is outside its own region, it draws nothing") {
  // A point far from the highlight (N.H < s_t there): every ray ends where it starts, the
  // moments have no area, and the footprint is the empty one (highlight/projector.h), not eq.
  // 8's box: the region is empty. The projector still exists, with eq. 8's tracking size, and
  // its record says it draws nothing: not fitted, half-sizes 0 at p, no triangles kept.
  const mesh::ProceduralMesh pm = sphere(1.0, 32, 16);
  const mesh::MeshAdjacency adjacency = mesh::build_adjacency(pm.mesh);
  const ObjectLight light = directional({0, 0, 1});
  const ObjectEye eye = orthographic({0, 0, 1});
  SpecularPoint p = the_point(pm, light, eye);
  p.triangle = 0;  // elsewhere on the sphere, its frame kept
  const std::array<int32_t, 3>& v = pm.mesh.triangles[0];
  p.alpha = p.beta = p.gamma = 1.0 / 3;
  p.position = (pm.mesh.positions[size_t(v[0])] + pm.mesh.positions[size_t(v[1])] +
                pm.mesh.positions[size_t(v[2])]) /
               3.0;
  p.normal = glm::normalize(pm.mesh.normals[size_t(v[0])] + pm.mesh.normals[size_t(v[1])] +
                            pm.mesh.normals[size_t(v[2])]);
  aim_e_max(p, {1, 0, 0});
  ProjectorParams params = traced_params(0.9);
  params.translate_right = 0.5;  // the controls move and turn nothing that is not there
  params.rotation = 0.3;
  const TracedFootprint t = trace_footprint(pm.mesh, adjacency, p, light, eye, params);
  CHECK_FALSE(t.trace.fitted);
  for (int k = 0; k < t.trace.rays; ++k) CHECK(t.trace.extent[size_t(k)] == 0);
  CHECK(t.footprint.half_max == 0);
  CHECK(t.footprint.half_min == 0);
  CHECK(t.footprint.offset_max == 0);
  CHECK(t.footprint.offset_min == 0);

  // In a frame's projectors: listed, tracked by eq. 8's size, drawing nothing.
  HighlightSettings settings;
  settings.projector = params;
  const FrameLight fl{.index = 0, .light = light, .settings = settings};
  ThreadPool pool(1);
  RestrictionWorkspaces workspaces;
  std::vector<HighlightProjector> out;
  make_light_projectors(pm.mesh, adjacency, {p}, fl, eye, pool, workspaces, &out);
  REQUIRE(out.size() == 1);
  const HighlightProjector& hp = out[0];
  CHECK_FALSE(draws(hp.projector));
  CHECK(hp.projector.half_right == 0);
  CHECK(hp.projector.half_up == 0);
  CHECK(hp.projector.half_depth == 0);
  CHECK(hp.projector.centre == p.position);
  CHECK(hp.triangles.empty());
  CHECK(hp.visited == 0);
  const Footprint paper = paper_footprint(p, params);
  CHECK(hp.tracking_size == std::max(paper.half_max, paper.half_min));
  CHECK(hp.tracking_size > 0);
  const nlohmann::json j = projectors_to_json(out)["projectors"][0];
  CHECK(j["traced"]["fitted"] == false);
  CHECK(j["half_sizes"] == nlohmann::json::array({0.0, 0.0, 0.0}));
  CHECK(j["triangles"].empty());
  // The same point under the paper's footprint draws eq. 8's box there (the sphere's
  // restriction keeps its triangles): the traced one's emptiness is the footprint's.
  settings.projector.footprint = FootprintKind::kPaper;
  const FrameLight paper_light{.index = 0, .light = light, .settings = settings};
  std::vector<HighlightProjector> paper_out;
  make_light_projectors(pm.mesh, adjacency, {p}, paper_light, eye, pool, workspaces, &paper_out);
  REQUIRE(paper_out.size() == 1);
  CHECK(draws(paper_out[0].projector));
  CHECK_FALSE(paper_out[0].triangles.empty());
}

TEST_CASE(
    "traced footprint: in the frame's projectors and JSON (any pool) with eq. 8's tracking size") {
  const mesh::ProceduralMesh pm = ellipsoid({1.0, 0.7, 0.5}, 48, 24);
  const mesh::MeshAdjacency adjacency = mesh::build_adjacency(pm.mesh);
  const PrincipalFrames frames = frames_from_truth(pm);
  HighlightSettings settings;
  settings.projector = traced_params(0.9, 8);
  const std::vector<ObjectLight> lights = {directional({0.4, 0.8, 0.5}),
                                           directional({-0.6, 0.3, 0.8})};
  const ObjectEye eye = orthographic({0.3, 0.2, 1});
  RestrictionWorkspaces w1, w3;
  ThreadPool one(1), three(3);
  const auto a = all_projectors(pm.mesh, adjacency, frames, lights, eye, settings, one, w1);
  const auto b = all_projectors(pm.mesh, adjacency, frames, lights, eye, settings, three, w3);
  REQUIRE(a.size() == 2);
  const nlohmann::json ja = projectors_to_json(a), jb = projectors_to_json(b);
  CHECK(ja.dump() == jb.dump());
  const nlohmann::json& traced = ja["projectors"][0]["traced"];
  CHECK(traced["rays"] == 8);
  CHECK(traced["extents"].size() == 8);
  CHECK(traced["ends"].size() == 8);
  CHECK(traced["ends"][0] == "threshold");
  CHECK(traced["fitted"] == true);
  // The projector's box is the traced ellipse: its centre is p moved by the offset.
  const Projector& pr = a[0].projector;
  CHECK(glm::distance(pr.centre, a[0].point.position) > 0);
  CHECK(pr.half_depth == doctest::Approx(std::max(pr.half_right, pr.half_up) +
                                         glm::distance(pr.centre, a[0].point.position)));
  // The paper's projectors have no "traced" entry: their JSON is what it was.
  settings.projector.footprint = FootprintKind::kPaper;
  const auto c = all_projectors(pm.mesh, adjacency, frames, lights, eye, settings, one, w1);
  CHECK_FALSE(projectors_to_json(c)["projectors"][0].contains("traced"));
  CHECK(c[0].trace.rays == 0);

  // The tracker's unit (highlight/tracking.h): the gate is the maximum point's, so a traced
  // projector carries the paper projector's larger half-size, scale controls and all, not its
  // own box's.
  settings.projector.scale_max = 1.5;
  settings.projector.scale_min = 0.8;
  const auto paper = all_projectors(pm.mesh, adjacency, frames, lights, eye, settings, one, w1);
  settings.projector.footprint = FootprintKind::kTraced;
  const auto scaled = all_projectors(pm.mesh, adjacency, frames, lights, eye, settings, one, w1);
  REQUIRE(paper.size() == 2);
  REQUIRE(scaled.size() == 2);
  for (size_t i = 0; i < 2; ++i) {
    const Projector& q = paper[i].projector;
    CHECK(paper[i].tracking_size == std::max(q.half_right, q.half_up));
    CHECK(scaled[i].tracking_size == paper[i].tracking_size);
    // The traced box differs from eq. 8's, so the check above tells the two apart.
    CHECK(std::max(scaled[i].projector.half_right, scaled[i].projector.half_up) !=
          doctest::Approx(paper[i].tracking_size).epsilon(0.01));
  }
}

TEST_CASE("traced footprint: the polish's AVX2 lanes give the SSE2 lanes' bits") {
  // The polish's objective runs four rays a register where the CPU has AVX2, two otherwise;
  // the footprint must not depend on which (determinism across machines). Off-centre regions
  // whose polish moves the moments' semi-axes, at every ray count a scene may ask for.
  if (best_vector_isa() != VectorIsa::kAvx2) {
    WARN("no AVX2 on this CPU: the AVX2 lanes are not exercised");
    return;
  }
  ObjectEye eye;
  eye.position = {0.4, 0.3, 4.0};
  const Lit lits[] = {
      Lit(ellipsoid({1.0, 0.7, 0.5}, 96, 48), directional({0.4, 0.8, 0.5}),
          orthographic({0.3, 0.2, 1})),
      Lit(ellipsoid({1.3, 0.9, 0.7}, 48, 24), directional({-0.5, 0.6, 0.7}), eye),
  };
  for (const Lit& lit : lits)
    for (const double s_t : {0.8, 0.9, 0.95})
      for (int rays = 4; rays <= kMaxFootprintRays; rays += 4) {
        const ProjectorParams params = traced_params(s_t, rays);
        const TracedFootprint wide = trace_footprint(lit.pm.mesh, lit.adjacency, lit.point,
                                                     lit.light, lit.eye, params, VectorIsa::kAvx2);
        const TracedFootprint narrow =
            trace_footprint(lit.pm.mesh, lit.adjacency, lit.point, lit.light, lit.eye, params,
                            VectorIsa::kBaseline);
        CAPTURE(s_t);
        CAPTURE(rays);
        REQUIRE(wide.trace.fitted);
        CHECK(wide.footprint.half_max == narrow.footprint.half_max);  // to the bit
        CHECK(wide.footprint.half_min == narrow.footprint.half_min);
        CHECK(wide.footprint.offset_max == narrow.footprint.offset_max);
        CHECK(wide.footprint.offset_min == narrow.footprint.offset_min);
      }
}
