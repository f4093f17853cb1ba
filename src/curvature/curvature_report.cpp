#include "glint/curvature/curvature_report.h"

#include <algorithm>
#include <cstdio>

namespace glint::curvature {

std::string curvature_csv(const mesh::TriangleMesh& mesh, const CurvatureField& f) {
  std::string s =
      "vertex,x,y,z,nx,ny,nz,kappa_max,kappa_min,emax_x,emax_y,emax_z,emin_x,emin_y,emin_z\n";
  char buf[512];
  for (int32_t v = 0; v < mesh.vertex_count(); ++v) {
    const glm::dvec3 &p = mesh.positions[v], &n = f.normal[v], &a = f.e_max[v], &b = f.e_min[v];
    std::snprintf(buf, sizeof buf,
                  "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                  "%.17g,%.17g\n",
                  v, p.x, p.y, p.z, n.x, n.y, n.z, f.kappa_max[v], f.kappa_min[v], a.x, a.y, a.z,
                  b.x, b.y, b.z);
    s += buf;
  }
  return s;
}

namespace {
nlohmann::ordered_json order_statistics(std::vector<double> v) {
  nlohmann::ordered_json j;
  if (v.empty()) return j;
  std::sort(v.begin(), v.end());
  // The mean is summed in sorted order: a fixed order, so it is reproducible too.
  double sum = 0;
  for (double x : v) sum += x;
  j["min"] = v.front();
  j["median"] = v[v.size() / 2];
  j["max"] = v.back();
  j["mean"] = sum / double(v.size());
  return j;
}
}  // namespace

nlohmann::json curvature_summary(const CurvatureField& f) {
  nlohmann::ordered_json j;
  j["version"] = 1;
  j["vertices"] = f.kappa_max.size();
  j["radius_used"] = f.radius_used;
  j["mean_edge_length"] = f.mean_edge_length;
  j["skipped"] = f.skipped.size();
  j["kappa_max"] = order_statistics(f.kappa_max);
  j["kappa_min"] = order_statistics(f.kappa_min);
  size_t anisotropic = 0;
  for (double w : f.anisotropy_weight) anisotropic += w >= 1.0;
  j["anisotropic_fraction"] =
      f.kappa_max.empty() ? 0.0 : double(anisotropic) / double(f.kappa_max.size());
  return j;
}

}  // namespace glint::curvature
