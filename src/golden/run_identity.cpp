// Digests for the run identity of report parts (see run_identity.h).
#include "glint/golden/run_identity.h"

#include <sha2.h>

#include <algorithm>
#include <vector>

#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/input_file.h"

namespace glint::golden {
namespace fs = std::filesystem;

namespace {

class Sha256 {
 public:
  Sha256() { SHA256Init(&context_); }
  void update(const char* data, std::size_t n) {
    SHA256Update(&context_, reinterpret_cast<const uint8_t*>(data), n);
  }
  void update(const std::string& s) { update(s.data(), s.size()); }
  std::string digest() {
    uint8_t out[SHA256_DIGEST_LENGTH];
    SHA256Final(out, &context_);
    static const char* hex = "0123456789abcdef";
    std::string s = "sha256:";
    for (const uint8_t b : out) s += hex[b >> 4], s += hex[b & 15];
    return s;
  }

 private:
  SHA2_CTX context_;
};

}  // namespace

std::string sha256_of_bytes(const std::string& bytes) {
  Sha256 h;
  h.update(bytes);
  return h.digest();
}

std::string sha256_of_file(const fs::path& path) {
  RegularFile file(path);
  Sha256 h;
  std::vector<char> buffer(std::size_t(1) << 16);
  for (std::size_t n; (n = file.read(buffer.data(), buffer.size())) > 0;)
    h.update(buffer.data(), n);
  return h.digest();
}

std::string sha256_of_tree(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "no such folder");
  std::vector<std::string> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    std::error_code type_ec;
    if (it->is_regular_file(type_ec) && !is_glint_temporary(it->path()))
      files.push_back(it->path().lexically_relative(dir).generic_string());
  }
  if (ec) throw InputError(dir.string(), "", "cannot list: " + ec.message());
  std::sort(files.begin(), files.end());
  Sha256 h;
  for (const auto& f : files) {
    const fs::path p = dir / f;
    const std::string size = std::to_string(fs::file_size(p));
    h.update(f.c_str(), f.size() + 1);  // with its NUL
    h.update(size.c_str(), size.size() + 1);
    h.update(sha256_of_file(p) + "\n");
  }
  return h.digest();
}

bool is_sha256_digest(const std::string& digest) {
  return digest.size() == 7 + 64 && digest.rfind("sha256:", 0) == 0 &&
         std::all_of(digest.begin() + 7, digest.end(),
                     [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

}  // namespace glint::golden
