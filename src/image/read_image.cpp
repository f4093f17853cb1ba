#include "glint/image/read_image.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <system_error>

#include "glint/core/error.h"
#include "image/image_file.h"

namespace glint::image {

namespace detail {

namespace {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

bool starts(const unsigned char* b, std::size_t n, const char* magic, std::size_t m) {
  return n >= m && std::memcmp(b, magic, m) == 0;
}

// The format a file's first bytes announce ("" when none of these).
std::string format_by_signature(const unsigned char* b, std::size_t n) {
  if (starts(b, n, "\x89PNG\r\n\x1a\n", 8)) return "PNG";
  if (starts(b, n, "\x76\x2f\x31\x01", 4)) return "OpenEXR";
  if (starts(b, n, "\xff\xd8\xff", 3)) return "JPEG";
  if (starts(b, n, "II*\0", 4) || starts(b, n, "MM\0*", 4) || starts(b, n, "II+\0", 4) ||
      starts(b, n, "MM\0+", 4))
    return "TIFF";
  if (starts(b, n, "#?", 2)) return "Radiance HDR";
  if (starts(b, n, "GIF8", 4)) return "GIF";
  if (starts(b, n, "RIFF", 4) && n >= 12 && std::memcmp(b + 8, "WEBP", 4) == 0) return "WebP";
  if (starts(b, n, "8BPS", 4)) return "Photoshop";
  if (starts(b, n, "SDPX", 4) || starts(b, n, "XPDS", 4)) return "DPX";
  if (starts(b, n, "\x80\x2a\x5f\xd7", 4)) return "Cineon";
  if (starts(b, n, "\xff\x4f\xff\x51", 4) || starts(b, n, "\0\0\0\x0cjP  ", 8)) return "JPEG 2000";
  if (n >= 12 && std::memcmp(b + 4, "ftyp", 4) == 0) return "HEIF";
  if (starts(b, n, "SIMPLE", 6)) return "FITS";
  if (starts(b, n, "BM", 2)) return "BMP";
  if (n >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '7') return "PNM";
  return "";
}

std::string file_type_name(fs::file_type t) {
  switch (t) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

}  // namespace

ImageFile inspect_image_file(const fs::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || st.type() == fs::file_type::not_found) throw InputError(name, "", "no such file");
  if (st.type() == fs::file_type::directory) throw InputError(name, "", "is a directory");
  // Never opened: a FIFO would block, a device (/dev/zero) never ends.
  if (st.type() != fs::file_type::regular)
    throw InputError(name, "", "not a regular file (" + file_type_name(st.type()) + ")");
  ImageFile f;
  f.size = fs::file_size(path, ec);
  if (ec) throw InputError(name, "", "cannot read: " + ec.message());
  if (f.size == 0) throw InputError(name, "", "empty file");
  unsigned char head[16] = {};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name, "", "cannot open for reading");
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const std::size_t n = static_cast<std::size_t>(in.gcount());
  f.format = format_by_signature(head, n);
  const std::string ext = lower_extension(path);
  if (f.format == "PNG") {
    f.kind = FileKind::kPng;
  } else if (f.format == "OpenEXR") {
    f.kind = FileKind::kExr;
  } else if (ext == ".png" || ext == ".exr") {
    throw InputError(name, "",
                     std::string("not a ") + (ext == ".png" ? "PNG" : "OpenEXR") +
                         " file: it does not start with the format's signature" +
                         (f.format.empty() ? "" : " (it looks like " + f.format + ")"));
  } else if (f.format.empty()) {
    f.format = ext.size() > 1 ? ext.substr(1) : "unrecognised";
    std::transform(f.format.begin(), f.format.end(), f.format.begin(),
                   [](unsigned char c) { return std::toupper(c); });
  }
  return f;
}

void check_declared_size(const fs::path& path, const std::string& format, std::uint64_t width,
                         std::uint64_t height, std::uint64_t channels, std::uint64_t raw_bytes,
                         std::uintmax_t file_size, double max_ratio) {
  const std::string dims = std::to_string(width) + "x" + std::to_string(height);
  // Divisions, not products: width * height * channels may overflow 64 bits.
  if (width == 0 || height == 0 || channels == 0)
    throw InputError(path.string(), "", format + " declares an empty image (" + dims + ")");
  if (width > kMaxImageValues / height || width * height > kMaxImageValues / channels)
    throw InputError(path.string(), "",
                     format + " declares " + dims + " pixels of " + std::to_string(channels) +
                         " channels, over glint's image memory budget of 2^28 values");
  if (max_ratio > 0 && static_cast<double>(raw_bytes) > max_ratio * double(file_size) + 4096)
    throw InputError(path.string(), "",
                     format + " declares " + dims + " pixels (" + std::to_string(raw_bytes) +
                         " bytes of data) but the file holds only " + std::to_string(file_size) +
                         " bytes: truncated or corrupt");
}

ReadResult read_any(const fs::path& path) {
  const ImageFile file = inspect_image_file(path);
  ReadResult r;
  switch (file.kind) {
    case FileKind::kPng:
      r = read_png(path, file);
      break;
    case FileKind::kExr:
      r = read_exr(path, file);
      break;
    case FileKind::kOther:
      r = read_with_oiio(path, file);
      break;
  }
  if (!r.image.is_consistent())
    throw InputError(path.string(), "", "duplicate or empty channel names");
  return r;
}

}  // namespace detail

Image read_image(const std::filesystem::path& path) {
  return std::move(detail::read_any(path).image);
}

}  // namespace glint::image
