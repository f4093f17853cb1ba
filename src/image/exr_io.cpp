// OpenEXR reading and writing through OpenEXR's C core (libOpenEXRCore): it parses a header
// without allocating image-sized buffers, so a file is checked first, and it decodes and
// encodes chunks straight from and into glint's interleaved float rows. The C++ library
// (libOpenEXR with Iex, IlmThread, Imath) is not linked: loading those four C++ libraries
// was about 3 ms of every glint process's start, --help included (README, issue 17).
#include <OpenEXR/openexr.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "glint/core/atomic_file.h"
#include "glint/core/error.h"
#include "glint/core/input_file.h"
#include "glint/image/write_image.h"
#include "image/image_file.h"

namespace glint::image {

namespace {

namespace fs = std::filesystem;

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// The order OpenImageIO 2.4 presents an EXR's channels in (its exrinput.cpp, which glint's
// diff reports and dumps listed before): by layer ("N." of "N.x"; "" for none), then within
// a layer the reserved names first (R, G, B, ..., A, ..., Z) -- X, Y, Z before the rest when
// the layer has X and Y or Z -- then the remaining names in byte order.
struct ChannelKey {
  std::string name, layer, suffix;  // strings, not views: sorting moves the names
  int special = 10000;
};

std::vector<std::string> oiio_channel_order(std::vector<std::string> names) {
  static const char* const kSpecial[] = {"R",    "Red",  "G",  "Green", "B",     "Blue", "Y",
                                         "real", "imag", "A",  "Alpha", "AR",    "RA",   "AG",
                                         "GA",   "AB",   "BA", "Z",     "Depth", "Zback"};
  static const char* const kSpecialXyz[] = {"R",  "Red", "G",    "Green", "B",  "Blue",  "X",
                                            "Y",  "Z",   "real", "imag",  "A",  "Alpha", "AR",
                                            "RA", "AG",  "GA",   "AB",    "BA", "Depth", "Zback"};
  std::vector<ChannelKey> keys(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    keys[i].name = std::move(names[i]);
    const std::string& full = keys[i].name;
    const std::size_t dot = full.find_last_of('.');
    keys[i].layer = dot == std::string::npos ? std::string() : full.substr(0, dot + 1);
    keys[i].suffix = dot == std::string::npos ? full : full.substr(dot + 1);
  }
  std::sort(keys.begin(), keys.end(),
            [](const ChannelKey& a, const ChannelKey& b) { return a.layer < b.layer; });
  for (auto begin = keys.begin(); begin != keys.end();) {
    auto end = std::find_if(begin, keys.end(),
                            [&](const ChannelKey& k) { return k.layer != begin->layer; });
    auto has = [&](const char* s) {
      return std::any_of(begin, end, [&](const ChannelKey& k) { return iequals(k.suffix, s); });
    };
    const bool xyz = has("X") && (has("Y") || has("Z"));
    const char* const* table = xyz ? kSpecialXyz : kSpecial;
    const std::size_t table_size = xyz ? std::size(kSpecialXyz) : std::size(kSpecial);
    for (auto k = begin; k != end; ++k) {
      for (std::size_t i = 0; i < table_size; ++i)
        if (iequals(k->suffix, table[i])) {
          k->special = static_cast<int>(i);
          break;
        }
    }
    std::sort(begin, end, [](const ChannelKey& a, const ChannelKey& b) {
      return a.special != b.special ? a.special < b.special : a.suffix < b.suffix;
    });
    begin = end;
  }
  std::vector<std::string> out;
  for (auto& k : keys) out.push_back(std::move(k.name));
  return out;
}

// Header facts, read and checked through OpenEXR's C core before the C++ library (which
// sizes buffers from the header) sees the file.
struct ExrHeader {
  int min_x = 0, min_y = 0, width = 0, height = 0;
  bool tiled = false;
  std::vector<std::string> channels;  // as stored (sorted by name)
  bool all_uint = true;               // every channel 32-bit unsigned integer
  exr_compression_t compression = EXR_COMPRESSION_NONE;
};

// The core's first message about a file: the most specific one (a bad header names the
// attribute first, then reports the required attributes that parsing it cost). Attribute
// names are the file's bytes, so the message is made printable (quote_for_message).
struct CoreMessage {
  std::string text;
};

void on_core_error(exr_const_context_t ctxt, exr_result_t code, const char* msg) {
  void* user = nullptr;
  if (exr_get_user_data(ctxt, &user) != EXR_ERR_SUCCESS || !user) return;
  auto* m = static_cast<CoreMessage*>(user);
  if (m->text.empty())
    m->text = quote_for_message(msg ? msg : exr_get_error_code_as_string(code), 200);
}

// `message`'s text, or the name of the core's result code when the core said nothing.
std::string core_reason(const CoreMessage& message, exr_result_t rv) {
  return message.text.empty() ? exr_get_error_code_as_string(rv) : message.text;
}

// The largest ratio of raw to stored bytes each compression can reach (0: no bound known,
// the memory budget alone applies): deflate's 1032:1 for ZIP; PXR24 stores a float in 3
// bytes before deflate; RLE's runs are 2 bytes for at most 128; B44 a 4x4 block of halves
// (32 bytes) in at least 3.
double max_ratio(exr_compression_t c) {
  switch (c) {
    case EXR_COMPRESSION_NONE:
      return 1;
    case EXR_COMPRESSION_RLE:
      return 64;
    case EXR_COMPRESSION_ZIPS:
    case EXR_COMPRESSION_ZIP:
      return 1032;
    case EXR_COMPRESSION_PXR24:
      return 1032 * 4.0 / 3.0;
    case EXR_COMPRESSION_B44:
    case EXR_COMPRESSION_B44A:
      return 11;
    default:
      return 0;  // PIZ, DWAA, DWAB
  }
}

ExrHeader check_header(const fs::path& path, const detail::ImageFile& file) {
  const std::string name = path.string();
  CoreMessage message;
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = on_core_error;
  init.user_data = &message;
  exr_context_t ctxt = nullptr;
  if (const exr_result_t rv = exr_start_read(&ctxt, path.c_str(), &init); rv != EXR_ERR_SUCCESS) {
    exr_finish(&ctxt);
    throw InputError(name, "", "corrupt OpenEXR header: " + core_reason(message, rv));
  }
  struct Finish {
    exr_context_t* c;
    ~Finish() { exr_finish(c); }
  } finish{&ctxt};

  int parts = 0;
  exr_get_count(ctxt, &parts);
  if (parts != 1)
    throw InputError(name, "",
                     "multi-part OpenEXR (" + std::to_string(parts) +
                         " parts): glint reads single-part files (one image per file)");
  exr_storage_t storage = EXR_STORAGE_SCANLINE;
  exr_get_storage(ctxt, 0, &storage);
  if (storage != EXR_STORAGE_SCANLINE && storage != EXR_STORAGE_TILED)
    throw InputError(name, "", "deep OpenEXR: glint reads flat (scanline or tiled) images only");
  exr_attr_box2i_t dw{};
  const exr_attr_chlist_t* list = nullptr;
  exr_compression_t compression = EXR_COMPRESSION_NONE;
  int32_t chunks = 0;
  if (exr_get_data_window(ctxt, 0, &dw) != EXR_ERR_SUCCESS ||
      exr_get_channels(ctxt, 0, &list) != EXR_ERR_SUCCESS || !list ||
      exr_get_compression(ctxt, 0, &compression) != EXR_ERR_SUCCESS ||
      exr_get_chunk_count(ctxt, 0, &chunks) != EXR_ERR_SUCCESS || chunks < 1)
    throw InputError(name, "",
                     "corrupt OpenEXR header: " + core_reason(message, EXR_ERR_FILE_BAD_HEADER));
  ExrHeader h;
  const int64_t w = int64_t(dw.max.x) - dw.min.x + 1, ht = int64_t(dw.max.y) - dw.min.y + 1;
  if (w < 1 || ht < 1 || list->num_channels < 1)
    throw InputError(name, "", "OpenEXR with no pixels or no channels");
  std::uint64_t bytes_per_pixel = 0;
  for (int c = 0; c < list->num_channels; ++c) {
    const exr_attr_chlist_entry_t& e = list->entries[c];
    const std::string cname(e.name.str, e.name.length);
    if (e.x_sampling != 1 || e.y_sampling != 1)
      throw InputError(name, "channel " + cname,
                       "subsampled (" + std::to_string(e.x_sampling) + "x" +
                           std::to_string(e.y_sampling) +
                           "): glint reads full-resolution channels");
    if (e.pixel_type != EXR_PIXEL_HALF && e.pixel_type != EXR_PIXEL_FLOAT &&
        e.pixel_type != EXR_PIXEL_UINT)
      throw InputError(name, "channel " + cname,
                       "unknown pixel type " + std::to_string(int(e.pixel_type)));
    h.all_uint = h.all_uint && e.pixel_type == EXR_PIXEL_UINT;
    bytes_per_pixel += e.pixel_type == EXR_PIXEL_HALF ? 2 : 4;
    h.channels.push_back(cname);
  }
  detail::check_declared_size(
      path, "OpenEXR", std::uint64_t(w), std::uint64_t(ht), std::uint64_t(list->num_channels),
      std::uint64_t(w) * std::uint64_t(ht) * bytes_per_pixel, file.size, max_ratio(compression));
  if (storage == EXR_STORAGE_TILED) {
    uint32_t tx = 0, ty = 0;
    exr_tile_level_mode_t level{};
    exr_tile_round_mode_t round{};
    if (exr_get_tile_descriptor(ctxt, 0, &tx, &ty, &level, &round) != EXR_ERR_SUCCESS)
      throw InputError(name, "",
                       "corrupt OpenEXR header: " + core_reason(message, EXR_ERR_FILE_BAD_HEADER));
    detail::check_declared_size(path, "OpenEXR tile size", tx, ty,
                                std::uint64_t(list->num_channels), 0, file.size, 0);
  }
  // Every chunk has its 8-byte entry in the offset table and, where that points, a header
  // (scanline: y and size, 8 bytes; tile: 4 coordinates and size, 20) and at least one byte
  // of data. A header claiming more chunks than that is refused before the core reads the
  // table (it allocates it whole: 64 MiB for a 341-byte PIZ file claiming 1 x 2^28 pixels)
  // and before the image is allocated. PIZ and DWA have no ratio bound above, so this and
  // the 2^28-value budget are what bounds them.
  const std::uint64_t min_chunk = storage == EXR_STORAGE_TILED ? 8 + 20 + 1 : 8 + 8 + 1;
  if (std::uint64_t(chunks) > file.size / min_chunk)
    throw InputError(name, "",
                     "OpenEXR declares " + std::to_string(chunks) + " chunks of pixel data (" +
                         std::to_string(w) + "x" + std::to_string(ht) +
                         " pixels) but the file holds only " + std::to_string(file.size) +
                         " bytes: truncated or corrupt");
  h.min_x = dw.min.x, h.min_y = dw.min.y;
  h.width = static_cast<int>(w), h.height = static_cast<int>(ht);
  h.tiled = storage == EXR_STORAGE_TILED;
  h.compression = compression;
  return h;
}

// Compressions OpenEXR 3.1.5's C core does not decode right: B44 and B44A give wrong values for
// float and integer channels and garbage (NaN) in a partial corner tile (3.1.6 fixed its scratch
// buffer size for partial blocks); DWAA and DWAB it does not implement. Files so compressed are
// read by OpenEXR's C++ library through the OpenImageIO module (after check_header's bounds and
// decode_pixels' check of every chunk's table entry), with OpenImageIO's values and channel order,
// which is what the C-core path matches elsewhere (tests/image/formats_test.cpp). glint never
// writes them.
bool core_cannot_decode(exr_compression_t c) {
  return c == EXR_COMPRESSION_B44 || c == EXR_COMPRESSION_B44A || c == EXR_COMPRESSION_DWAA ||
         c == EXR_COMPRESSION_DWAB;
}

// A file's pixels through OpenEXR's C core, chunk by chunk (scanline blocks, or level 0's tiles),
// into `img` (float, interleaved in img.channels' order). The core unpacks each chunk into one
// plane per channel (a chunk-sized scratch buffer), and glint puts every plane's values into the
// channel of the same name. Never into the interleaved rows directly: the core then picks a
// specialised routine by the order of the destination pointers, and OpenEXR 3.1.5's half-to-float
// routine for four channels stored A, B, G, R with destinations in reverse ("interleave_rev")
// writes the file's A, B, G, R into R, G, B, A: every half RGBA file read reversed (issue 24). A
// plane per channel leaves the core nothing to infer. Half and float become float exactly (the
// core's conversion); 32-bit unsigned integers are scaled to [0, 1] as OpenImageIO 2.4 reads them.
// Every chunk's table entry and header is read and checked first (the core checks offsets and sizes
// against the file; check_header bounded their number by the file's size), and only then are the
// image's pixels allocated: a corrupt table costs no image-sized allocation. Throws InputError with
// the core's message. Returns false, having allocated nothing, for a compression the core cannot
// decode (core_cannot_decode): the caller reads the file another way.
bool decode_pixels(const fs::path& path, const ExrHeader& h, Image& img) {
  const std::string name = path.string();
  CoreMessage message;
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = on_core_error;
  init.user_data = &message;
  init.flags = EXR_CONTEXT_FLAG_SILENT_HEADER_PARSE;
  exr_context_t ctxt = nullptr;
  exr_decode_pipeline_t decoder = EXR_DECODE_PIPELINE_INITIALIZER;
  bool initialised = false;
  struct Finish {
    exr_context_t* c;
    exr_decode_pipeline_t* d;
    bool* initialised;
    ~Finish() {
      if (*initialised) exr_decoding_destroy(*c, d);
      exr_finish(c);
    }
  } finish{&ctxt, &decoder, &initialised};
  const auto check = [&](exr_result_t rv) {
    if (rv != EXR_ERR_SUCCESS)
      throw InputError(name, "", "corrupt OpenEXR: " + core_reason(message, rv));
  };
  check(exr_start_read(&ctxt, path.c_str(), &init));
  // Each chunk with the data-window position of its top-left pixel.
  struct PlacedChunk {
    exr_chunk_info_t chunk;
    int64_t x, y;
  };
  std::vector<PlacedChunk> chunks;
  if (!h.tiled) {
    int32_t lines = 0;
    check(exr_get_scanlines_per_chunk(ctxt, 0, &lines));
    GLINT_CHECK(lines >= 1);
    for (int64_t y = h.min_y; y < int64_t(h.min_y) + h.height; y += lines) {
      exr_chunk_info_t chunk{};
      check(exr_read_scanline_chunk_info(ctxt, 0, static_cast<int>(y), &chunk));
      chunks.push_back({chunk, 0, chunk.start_y - int64_t(h.min_y)});
    }
  } else {
    // Level 0 only (the full-resolution image; mip and rip levels are not read).
    int32_t tw = 0, th = 0;
    check(exr_get_tile_sizes(ctxt, 0, 0, 0, &tw, &th));
    GLINT_CHECK(tw >= 1 && th >= 1);
    for (int64_t ty = 0; ty * th < h.height; ++ty)
      for (int64_t tx = 0; tx * tw < h.width; ++tx) {
        exr_chunk_info_t chunk{};
        check(exr_read_tile_chunk_info(ctxt, 0, static_cast<int>(tx), static_cast<int>(ty), 0, 0,
                                       &chunk));
        chunks.push_back({chunk, tx * tw, ty * th});
      }
  }
  for (const PlacedChunk& p : chunks)
    if (p.x < 0 || p.y < 0 || p.chunk.width < 1 || p.chunk.height < 1 ||
        p.x + p.chunk.width > h.width || p.y + p.chunk.height > h.height)
      throw InputError(name, "", "corrupt OpenEXR: a chunk outside the data window");
  if (core_cannot_decode(h.compression)) return false;  // the table checked, nothing allocated
  // OpenImageIO's convert_type<uint32_t, float>: the code rounded to float, times 1 / max code
  // in float (which is 2^-32: 4294967295 rounds to 2^32).
  constexpr float kUintScale = 1.0f / static_cast<float>(4294967295u);
  const std::size_t nc = img.channels.size();
  img.pixels.resize(std::size_t(h.width) * h.height * nc);
  std::vector<std::size_t> slot;      // per decoder channel, its index in img.channels
  std::vector<std::uint32_t> planes;  // per decoder channel, one chunk's values (4 bytes)
  std::size_t plane_size = 0;         // values per plane: the largest chunk's pixels
  for (const PlacedChunk& p : chunks)
    plane_size = std::max(plane_size, std::size_t(p.chunk.width) * std::size_t(p.chunk.height));
  for (const PlacedChunk& p : chunks) {
    if (!initialised) {
      check(exr_decoding_initialize(ctxt, 0, &p.chunk, &decoder));
      initialised = true;
      for (int c = 0; c < decoder.channel_count; ++c) {
        const std::string cname = decoder.channels[c].channel_name;
        slot.push_back(static_cast<std::size_t>(
            std::find(img.channels.begin(), img.channels.end(), cname) - img.channels.begin()));
        GLINT_CHECK(slot.back() < nc);
      }
      planes.resize(plane_size * std::size_t(decoder.channel_count));
    } else {
      check(exr_decoding_update(ctxt, 0, &p.chunk, &decoder));
    }
    const std::size_t chunk_width = std::size_t(p.chunk.width);
    for (int c = 0; c < decoder.channel_count; ++c) {
      exr_coding_channel_info_t& ch = decoder.channels[c];
      const bool uint = ch.data_type == EXR_PIXEL_UINT;
      ch.decode_to_ptr = reinterpret_cast<uint8_t*>(planes.data() + std::size_t(c) * plane_size);
      ch.user_pixel_stride = 4;
      ch.user_line_stride = static_cast<int32_t>(chunk_width * 4);
      ch.user_data_type = uint ? EXR_PIXEL_UINT : EXR_PIXEL_FLOAT;
      ch.user_bytes_per_element = 4;
    }
    // Picked once: they depend on the channels' types and the strides, the same every chunk.
    if (!decoder.unpack_and_convert_fn && !decoder.read_fn)
      check(exr_decoding_choose_default_routines(ctxt, 0, &decoder));
    check(exr_decoding_run(ctxt, 0, &decoder));
    // Row by row, each output pixel's values written together (the planes are read in
    // step): the image's rows are written once, in order.
    const std::size_t count = std::size_t(decoder.channel_count);
    for (int32_t y = 0; y < p.chunk.height; ++y) {
      float* row =
          img.pixels.data() + (std::size_t(p.y + y) * std::size_t(h.width) + std::size_t(p.x)) * nc;
      const std::size_t offset = std::size_t(y) * chunk_width;
      for (std::size_t c = 0; c < count; ++c) {
        const std::uint32_t* in = planes.data() + c * plane_size + offset;
        float* out = row + slot[c];
        if (decoder.channels[c].data_type == EXR_PIXEL_UINT) {
          for (std::size_t x = 0; x < chunk_width; ++x)
            out[x * nc] = static_cast<float>(in[x]) * kUintScale;
        } else {
          for (std::size_t x = 0; x < chunk_width; ++x) std::memcpy(out + x * nc, in + x, 4);
        }
      }
    }
  }
  return true;
}

}  // namespace

namespace detail {

ReadResult read_exr(const fs::path& path, const ImageFile& file) {
  const std::string name = path.string();
  const ExrHeader h = check_header(path, file);
  ReadResult out;
  // Half or float (integer channels only: not float, as OpenImageIO says); linear and alpha
  // associated either way (EXR's convention).
  out.is_float = !h.all_uint;
  out.declared_linear = true;
  Image& img = out.image;
  img.width = h.width;
  img.height = h.height;
  img.channels = oiio_channel_order(h.channels);
  // A file with a data window off the origin is read as OpenImageIO read it: the window's
  // pixels, row 0 its top row.
  if (!decode_pixels(path, h, img)) return read_with_oiio(path, file);
  return out;
}

void write_exr_file(const fs::path& path, const Image& image) {
  GLINT_CHECK(image.is_consistent() && image.width >= 1 && image.height >= 1 &&
              !image.channels.empty());
  const std::size_t nc = image.channels.size();
  const std::size_t pixel = nc * sizeof(float), line = std::size_t(image.width) * pixel;
  write_atomically(path, [&](const fs::path& temp) {
    CoreMessage message;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = on_core_error;
    init.user_data = &message;
    exr_context_t ctxt = nullptr;
    exr_encode_pipeline_t encoder = EXR_ENCODE_PIPELINE_INITIALIZER;
    bool initialised = false;
    struct Finish {
      exr_context_t* c;
      exr_encode_pipeline_t* e;
      bool* initialised;
      ~Finish() {
        if (*initialised) exr_encoding_destroy(*c, e);
        exr_finish(c);
      }
    } finish{&ctxt, &encoder, &initialised};
    const auto check = [&](exr_result_t rv) {
      if (rv != EXR_ERR_SUCCESS)
        throw std::runtime_error(temp.string() +
                                 ": cannot write OpenEXR: " + one_line(core_reason(message, rv)));
    };
    // The temporary file is written directly; write_atomically renames it when complete.
    check(exr_start_write(&ctxt, temp.c_str(), EXR_WRITE_FILE_DIRECTLY, &init));
    int part = 0;
    check(exr_add_part(ctxt, "", EXR_STORAGE_SCANLINE, &part));
    // Data and display window (0, 0)-(w-1, h-1), aspect 1, increasing y; no other attribute.
    check(exr_initialize_required_attr_simple(ctxt, part, image.width, image.height,
                                              EXR_COMPRESSION_ZIP));
    // Level 4: the C++ library's default, which wrote glint's EXRs before; its chunks and
    // these are the same bytes (the headers differ: the core lists the "type" attribute).
    check(exr_set_zip_compression_level(ctxt, part, 4));
    bool long_names = false;
    for (const auto& c : image.channels) {
      long_names = long_names || c.size() > 31;
      check(exr_add_channel(ctxt, part, c.c_str(), EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LOGARITHMIC, 1,
                            1));
    }
    if (long_names) check(exr_set_longname_support(ctxt, 1));
    check(exr_write_header(ctxt));
    int32_t lines = 0;
    check(exr_get_scanlines_per_chunk(ctxt, part, &lines));
    GLINT_CHECK(lines >= 1);
    const char* const base = reinterpret_cast<const char*>(image.pixels.data());
    for (int y = 0; y < image.height; y += lines) {
      exr_chunk_info_t chunk{};
      check(exr_write_scanline_chunk_info(ctxt, part, y, &chunk));
      if (!initialised) {
        check(exr_encoding_initialize(ctxt, part, &chunk, &encoder));
        initialised = true;
      } else {
        check(exr_encoding_update(ctxt, part, &chunk, &encoder));
      }
      for (int c = 0; c < encoder.channel_count; ++c) {
        exr_coding_channel_info_t& ch = encoder.channels[c];
        const std::size_t k = static_cast<std::size_t>(
            std::find(image.channels.begin(), image.channels.end(), ch.channel_name) -
            image.channels.begin());
        GLINT_CHECK(k < nc);
        ch.encode_from_ptr =
            reinterpret_cast<const uint8_t*>(base + std::size_t(y) * line + k * sizeof(float));
        ch.user_pixel_stride = static_cast<int32_t>(pixel);
        ch.user_line_stride = static_cast<int32_t>(line);
        ch.user_data_type = EXR_PIXEL_FLOAT;
        ch.user_bytes_per_element = sizeof(float);
      }
      if (!encoder.convert_and_pack_fn)
        check(exr_encoding_choose_default_routines(ctxt, part, &encoder));
      check(exr_encoding_run(ctxt, part, &encoder));
    }
    if (initialised) check(exr_encoding_destroy(ctxt, &encoder));
    initialised = false;
    // exr_finish writes the offset table; its failure is the file's.
    exr_context_t done = ctxt;
    ctxt = nullptr;
    check(exr_finish(&done));
  });
}

}  // namespace detail

}  // namespace glint::image
