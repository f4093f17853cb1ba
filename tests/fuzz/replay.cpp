// fuzz_replay TARGET PATH... -- runs the fuzz target TARGET (tests/fuzz/fuzz_targets.h) on
// every file under each PATH, as ctest does with the seed corpora and the kept findings
// (tests/fuzz/corpus/TARGET, tests/fuzz/regressions/TARGET). A finding aborts; so does an
// input that takes over kMaxSeconds (a bad file must cost bounded time: libFuzzer's own
// -timeout is 10 s under ASan, tools/fuzz.sh). A clean pass prints how many inputs ran and
// the slowest. Built with the normal compiler, so it also guards the release build's readers.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_targets.h"

namespace {
// Every corpus and regression input takes milliseconds; this is a hundredfold margin for a
// loaded machine and a sanitizer build.
constexpr double kMaxSeconds = 2.0;
}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_replay off|obj|ply|scene|image PATH...\n");
    return 2;
  }
  const auto target = glint::fuzz::find_target(argv[1]);
  if (!target) {
    std::fprintf(stderr, "fuzz_replay: unknown target '%s'\n", argv[1]);
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 2; i < argc; ++i) {
    if (fs::is_directory(argv[i])) {
      for (const auto& e : fs::recursive_directory_iterator(argv[i]))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.push_back(argv[i]);
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "fuzz_replay: no inputs under the given paths\n");
    return 1;  // a replay that replays nothing must not pass
  }
  double slowest = 0;
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "%s\n", f.string().c_str());
    const auto t0 = std::chrono::steady_clock::now();
    target(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s > kMaxSeconds) {
      std::fprintf(stderr, "fuzz_replay %s: %s took %.2f s, over the %.0f s bound\n", argv[1],
                   f.string().c_str(), s, kMaxSeconds);
      glint::fuzz::remove_scratch();
      return 1;
    }
    slowest = std::max(slowest, s);
  }
  glint::fuzz::remove_scratch();
  std::printf("fuzz_replay %s: %zu inputs, no finding, slowest %.3f s\n", argv[1], files.size(),
              slowest);
  return 0;
}
