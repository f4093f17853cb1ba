// Built with nothing but `pkg-config --cflags --libs glint` (tests/install/consumer.sh): FLIP of
// two 16 x 16 images, one with a bright pixel. Prints the mean; exit 0 when it is > 0.
#include <iostream>

#include "glint/diff/flip.h"

int main() {
  glint::image::Image a(16, 16, {"R", "G", "B"}), b = a;
  for (int c = 0; c < 3; ++c) b.at(8, 8, c) = 1.0f;
  glint::ThreadPool pool(1);
  glint::diff::flip::Options options;
  options.mode = glint::diff::flip::Mode::kDisplayLinear;
  const glint::diff::flip::Result r = glint::diff::flip::compare(a, b, options, pool);
  std::cout << "pkg-config consumer: FLIP mean " << r.figures.mean << "\n";
  return r.computed && r.figures.mean > 0 ? 0 : 1;
}
