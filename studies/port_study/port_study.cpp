// port_study -- where a port's image differs from glint's, by kind of pixel
// (docs/porting.md, "The GLSL port, measured").
//
//   port_study REFERENCE.exr PORT.exr
//
// REFERENCE is glint's render of the scene with `--aov Z,highlight` (R, G, B, A, Z,
// highlight); PORT the port's RGBA render of the same frame. Every pixel is put in one class:
//  - silhouette: within one pixel (8-neighbourhood) of a change between background and
//    surface (Z at the far plane or not), where rasterization rules decide coverage;
//  - texture border: not silhouette, and the highlight coverage is strictly between 0 and 1
//    there or changes between 0 and non-zero within the 8-neighbourhood: the projected
//    texture's edge, where interpolation and filtering decide the value;
//  - interior: the rest (shading arithmetic alone).
// Per class: the pixel count, the maximum error (over R, G, B, A) and the number of pixels
// whose error exceeds 1e-4, 1e-3, 1e-2 and 1e-1. One JSON object on stdout.
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "glint/core/error.h"
#include "glint/image/read_image.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: port_study REFERENCE.exr PORT.exr\n";
    return 2;
  }
  try {
    const glint::image::Image ref = glint::image::read_image(argv[1]);
    const glint::image::Image port = glint::image::read_image(argv[2]);
    const int z = ref.channel_index("Z"), h = ref.channel_index("highlight");
    if (z < 0 || h < 0) throw glint::InputError(argv[1], "", "needs the Z and highlight AOVs");
    if (port.width != ref.width || port.height != ref.height)
      throw glint::InputError(argv[2], "", "size differs from the reference");
    const int W = ref.width, H = ref.height;
    float far_z = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) far_z = std::max(far_z, ref.at(x, y, z));
    auto background = [&](int x, int y) { return ref.at(x, y, z) >= far_z; };
    auto covered = [&](int x, int y) { return ref.at(x, y, h) > 0.0f; };
    const std::array<double, 4> thresholds = {1e-4, 1e-3, 1e-2, 1e-1};
    const char* names[3] = {"silhouette", "texture_border", "interior"};
    struct Class {
      long pixels = 0;
      double max_error = 0;
      std::array<long, 4> over{};
    } classes[3];
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        bool silhouette = false, border = ref.at(x, y, h) > 0.0f && ref.at(x, y, h) < 1.0f;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int u = std::clamp(x + dx, 0, W - 1), v = std::clamp(y + dy, 0, H - 1);
            silhouette |= background(u, v) != background(x, y);
            border |= covered(u, v) != covered(x, y);
          }
        Class& c = classes[silhouette ? 0 : border ? 1 : 2];
        double e = 0;
        for (const char* channel : {"R", "G", "B", "A"}) {
          const int a = ref.channel_index(channel), b = port.channel_index(channel);
          if (a < 0 || b < 0) throw glint::InputError(argv[2], "", "needs R, G, B, A");
          e = std::max(e, double(std::abs(ref.at(x, y, a) - port.at(x, y, b))));
        }
        if (!std::isfinite(e)) e = INFINITY;
        ++c.pixels;
        c.max_error = std::max(c.max_error, e);
        for (size_t k = 0; k < thresholds.size(); ++k) c.over[k] += e > thresholds[k];
      }
    nlohmann::ordered_json j;
    j["pixels"] = long(W) * H;
    for (int k = 0; k < 3; ++k)
      j[names[k]] = {{"pixels", classes[k].pixels},     {"max_error", classes[k].max_error},
                     {"over_1e-4", classes[k].over[0]}, {"over_1e-3", classes[k].over[1]},
                     {"over_1e-2", classes[k].over[2]}, {"over_1e-1", classes[k].over[3]}};
    std::cout << j.dump(2) << "\n";
    return 0;
  } catch (const glint::InputError& e) {
    std::cerr << "port_study: " << e.what() << "\n";
    return 2;
  }
}
