// Connected components of failing pixels and per-channel figures (see clusters.h).
#include "glint/diff/clusters.h"

#include <cmath>

#include "glint/core/error.h"

namespace glint::diff {

std::vector<PixelCluster> label_clusters(const std::vector<uint8_t>& mask, int width, int height,
                                         std::vector<int32_t>* labels) {
  GLINT_CHECK(width >= 0 && height >= 0);
  GLINT_CHECK(mask.size() == size_t(width) * size_t(height));
  std::vector<int32_t> own;
  std::vector<int32_t>& label = labels ? *labels : own;
  label.assign(mask.size(), -1);
  std::vector<PixelCluster> out;
  std::vector<int64_t> stack;
  for (int64_t start = 0; start < int64_t(mask.size()); ++start) {
    if (!mask[size_t(start)] || label[size_t(start)] >= 0) continue;
    const int32_t id = int32_t(out.size());
    PixelCluster c;
    c.x0 = c.x1 = int(start % width), c.y0 = c.y1 = int(start / width);
    label[size_t(start)] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const int64_t p = stack.back();
      stack.pop_back();
      const int x = int(p % width), y = int(p / width);
      ++c.pixels;
      c.x0 = std::min(c.x0, x), c.x1 = std::max(c.x1, x);
      c.y0 = std::min(c.y0, y), c.y1 = std::max(c.y1, y);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const int64_t q = int64_t(ny) * width + nx;
          if (mask[size_t(q)] && label[size_t(q)] < 0) label[size_t(q)] = id, stack.push_back(q);
        }
    }
    out.push_back(c);
  }
  return out;
}

ClusterSummary find_clusters(const std::vector<uint8_t>& mask, int width, int height) {
  ClusterSummary out;
  for (const PixelCluster& c : label_clusters(mask, width, height)) {
    ++out.components;
    out.set_pixels += c.pixels;
    if (c.pixels > out.largest.pixels) out.largest = c;
  }
  return out;
}

std::vector<uint8_t> over_mask(const image::Image& a, const image::Image& b,
                               const std::vector<std::string>& channels, double abs, double rel) {
  GLINT_CHECK(a.width == b.width && a.height == b.height);
  std::vector<uint8_t> mask(size_t(a.width) * size_t(a.height), 0);
  for (const auto& name : channels) {
    const int ia = a.channel_index(name), ib = b.channel_index(name);
    GLINT_CHECK(ia >= 0 && ib >= 0);
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        const double va = a.at(x, y, ia), vb = b.at(x, y, ib);
        const double d = std::fabs(va - vb);
        bool over = !std::isfinite(va) || !std::isfinite(vb);
        if (!over && d > abs) over = rel == 0 || d / ((std::fabs(va) + std::fabs(vb)) / 2) > rel;
        if (over) mask[size_t(y) * size_t(a.width) + size_t(x)] = 1;
      }
  }
  return mask;
}

std::vector<ChannelStats> channel_stats(const image::Image& a, const image::Image& b,
                                        const std::vector<std::string>& channels) {
  GLINT_CHECK(a.width == b.width && a.height == b.height);
  std::vector<ChannelStats> out;
  for (const auto& name : channels) {
    const int ia = a.channel_index(name), ib = b.channel_index(name);
    GLINT_CHECK(ia >= 0 && ib >= 0);
    ChannelStats s;
    s.channel = name;
    double sum = 0;
    int64_t n = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) {
        const double va = a.at(x, y, ia), vb = b.at(x, y, ib);
        if (!std::isfinite(va) || !std::isfinite(vb)) {
          ++s.nonfinite;
          continue;
        }
        const double d = std::fabs(va - vb);
        sum += d, ++n;
        if (d > s.max_error) s.max_error = d, s.max_x = x, s.max_y = y;
      }
    s.mean_error = n > 0 ? sum / double(n) : 0;
    out.push_back(s);
  }
  return out;
}

}  // namespace glint::diff
