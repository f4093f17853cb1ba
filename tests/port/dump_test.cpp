// port::dump_name: the dump's file names, one per frame in a range.
#include <doctest/doctest.h>

#include "glint/port/dump.h"

using glint::port::dump_name;

TEST_CASE("dump_name: the name as it is for one frame, _%04d before the extension in a range") {
  CHECK(dump_name("frame.json", false, 7) == "frame.json");
  CHECK(dump_name("frame.json", true, 7) == "frame_0007.json");
  CHECK(dump_name("image.exr", true, 0) == "image_0000.exr");
  CHECK(dump_name("projectors.json", true, 12345) == "projectors_12345.json");
}
