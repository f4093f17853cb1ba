// One libFuzzer program per target (tools/fuzz.sh): GLINT_FUZZ_TARGET names the function of
// fuzz_targets.h, e.g. -DGLINT_FUZZ_TARGET=off.
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return glint::fuzz::GLINT_FUZZ_TARGET(data, size);
}
