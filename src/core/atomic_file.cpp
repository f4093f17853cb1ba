#include "glint/core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>

namespace glint {

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write) {
  namespace fs = std::filesystem;
  static std::atomic<int> counter{0};  // only makes temp names unique; holds no render state
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  // Keep the extension last so that format-sniffing writers (OpenImageIO) still see it.
  const fs::path temp =
      path.parent_path() / (path.stem().string() + ".tmp-" + std::to_string(getpid()) + "-" +
                            std::to_string(counter++) + path.extension().string());
  try {
    write(temp);
    fs::rename(temp, path);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
}

void write_text_atomically(const std::filesystem::path& path, const std::string& text) {
  write_atomically(path, [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(temp.string() + ": cannot write");
  });
}

}  // namespace glint
