// glint diff A B -- compare two images (glint/diff/diff_images.h has the exact semantics),
// or two JSON documents (both names ending in .json: glint/golden/json_compare.h).
//
// Exit codes (the README's table, shared by every glint command):
//   0 pass, 1 fail, 2 usage error or refused comparison, 3 size or channel mismatch (not
//   comparable), 4 file error (A or B missing or unreadable, or the -o heat map cannot be
//   written), 5 warn (within the fail thresholds, over a warn threshold).
// A usage error is never a failed comparison's code. An unexpected internal error exits 1
// (fail), so that it never reads as a pass.
// Images: an 8-bit sRGB PNG holds display codes, a linear EXR scene-referred values; compared
// raw they differ by the sRGB curve everywhere. So a PNG against a non-PNG is refused (exit
// 2, with the reason) unless --decode srgb converts the PNG's R, G, B to linear first
// (image/srgb.h; alpha stays as stored).
// Text on stdout: the verdict line first, then the figures; --json prints one JSON object
// instead. -o writes a PNG heat map of the per-pixel max-channel error.
// --metric flip judges the images by FLIP instead of the per-value thresholds (diff_flip.h).
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/diff_flip.h"
#include "cli/memory_budget.h"
#include "glint/core/error.h"
#include "glint/core/json_file.h"
#include "glint/diff/diff_images.h"
#include "glint/diff/diff_report.h"
#include "glint/golden/json_compare.h"
#include "glint/image/read_image.h"
#include "glint/image/srgb.h"
#include "glint/image/write_image.h"

namespace glint::cli {
namespace {

const CommandSpec kSpec{
    "diff",
    "A B [--fail T] [--failrel R] [--failpercent P] [--hardfail H] [--warn T] ... [-o heat.png]\n"
    "       glint diff A B --metric flip [--ppd 67] [--exposure START,STOP,COUNT]\n"
    "                  [--fail-flip-mean X] [--fail-flip-p95 Y] [-o heat.png]\n"
    "       glint diff A.json B.json [--abs A] [--rel R] [--json]",
    "compare two images or JSON documents: 0 pass, 1 fail, 2 usage, 3 mismatch, 4 file, 5 warn",
    2,
    2,
    {
        {"--fail", "T", "absolute error over which a value fails (default 1e-6)"},
        {"--failrel", "R", "also require relative error |a-b|/((|a|+|b|)/2) > R to fail (0: off)"},
        {"--failpercent", "P", "fail only when more than P% of pixels are over --fail (0)"},
        {"--hardfail", "H", "fail when any pixel is over H, whatever --failpercent (inf)"},
        {"--warn", "T", "absolute error over which a value warns (default 1e-6)"},
        {"--warnrel", "R", "relative condition for warnings, like --failrel (0: off)"},
        {"--warnpercent", "P", "warn only when more than P% of pixels are over --warn (0)"},
        {"--hardwarn", "H", "warn when any pixel is over H (inf)"},
        {"--channels", "LIST", "compare only these channels, by name (R,G,B); each must exist"},
        {"--allow-nonfinite", "", "accept NaN/Inf where both images hold the same at one place"},
        {"--json", "", "print the result as one JSON object"},
        {"-o", "heat.png", "write a heat map of the per-pixel max-channel error (PNG)", false,
         ".png"},
        {"--heat-scale", "S", "error drawn at the top of the heat map (default: max error)"},
        {"--decode", "srgb", "decode an 8-bit sRGB PNG's R, G, B to linear before comparing"},
        {"--metric", "pixel|flip",
         "pixel: the per-value thresholds (default); flip: NVIDIA's perceptual FLIP (LDR-FLIP "
         "for sRGB PNGs, HDR-FLIP for linear images)"},
        {"--ppd", "N", "FLIP: the viewer's pixels per degree (default 67)"},
        {"--exposure", "START,STOP,COUNT",
         "HDR-FLIP: the exposures (default: from the reference's luminance, as the paper says)"},
        {"--fail-flip-mean", "X", "FLIP: fail when the mean error is over X (in [0, 1])"},
        {"--fail-flip-p95", "Y", "FLIP: fail when the 95th percentile is over Y (in [0, 1])"},
        {"--threads", "N",
         "FLIP: worker threads (default: one a core, up to 2 more while cores are taken); the "
         "result is the same"},
        {"--abs", "A", "JSON: absolute tolerance of floats (default 0: exact)"},
        {"--rel", "R", "JSON: relative tolerance of floats, to max(|a|, |b|) (default 0)"},
        {"--max-memory", "BYTES",
         "refuse inputs needing more (512M, 8G; default 3/4 of the machine's memory)"},
    }};

}  // namespace

double parse_number(const Args& args, const std::string& name, double fallback) {
  auto text = args.get(name);
  if (!text) return fallback;
  if (*text == "inf" || *text == "infinity") return diff::DiffThresholds::kInf;
  double v = 0;
  const char* end = text->data() + text->size();
  auto [p, ec] = std::from_chars(text->data(), end, v);
  if (ec != std::errc() || p != end || !(v >= 0))
    throw UsageError("glint diff: " + name + " must be a number >= 0, got '" + *text + "'");
  return v;
}

namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    out.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

bool has_extension(const std::string& path, const std::string& ext) {
  std::string e = std::filesystem::path(path).extension().string();
  for (auto& ch : e) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return e == ext;
}

namespace {

int run_json(const Args& args) {
  for (const char* image_only :
       {"--fail", "--failrel", "--failpercent", "--hardfail", "--warn", "--warnrel",
        "--warnpercent", "--hardwarn", "--channels", "--allow-nonfinite", "-o", "--heat-scale",
        "--decode", "--metric", "--ppd", "--exposure", "--fail-flip-mean", "--fail-flip-p95",
        "--threads"})
    if (args.has(image_only))
      throw UsageError(std::string("glint diff: ") + image_only + " is for images, not JSON");
  golden::JsonTolerance t;
  t.number.abs = parse_number(args, "--abs", 0);
  t.number.rel = parse_number(args, "--rel", 0);
  const auto& files = args.positional();
  // Both documents are held at once: the second may take what the first left of the budget.
  const MemoryBudget budget = memory_budget(args, "diff");
  std::uint64_t held = 0;
  nlohmann::json doc[2];
  for (int i = 0; i < 2; ++i) {
    try {
      JsonLimits limits;
      limits.max_bytes = kStageJsonBytes;
      doc[i] = read_json_file(files[size_t(i)], json_limits(limits, budget, held));
    } catch (const MemoryBudgetError&) {
      throw;  // a run over its budget is exit 2, like every command's
    } catch (const InputError& e) {
      // Missing, not a regular file, not JSON, or over a limit: a file error (exit 4).
      std::cout << "FILE ERROR: " << e.what() << "\n";
      return 4;
    }
    held += json_memory_estimate(doc[i]);
  }
  const golden::JsonDiff d = golden::compare_json(doc[0], doc[1], t);
  const int code = d.equal ? 0 : 1;
  if (args.has("--json")) {
    nlohmann::json j = {{"verdict", d.equal ? "PASS" : "FAIL"},
                        {"exit_code", code},
                        {"difference_count", d.difference_count},
                        {"differences", d.differences},
                        {"floats_compared", d.floats_compared},
                        {"integers_compared", d.integers_compared},
                        {"max_abs_error", d.max_abs_error},
                        {"max_rel_error", d.max_rel_error},
                        {"max_abs_pointer", d.max_abs_pointer},
                        {"tolerance", {{"abs", t.number.abs}, {"rel", t.number.rel}}}};
    std::cout << j.dump(2) << "\n";
    return code;
  }
  std::cout << (d.equal ? "PASS" : "FAIL: " + std::to_string(d.difference_count) + " difference(s)")
            << "\n";
  for (const auto& line : d.differences) std::cout << "  " << line << "\n";
  if (d.difference_count > int64_t(d.differences.size()))
    std::cout << "  ... " << d.difference_count - int64_t(d.differences.size()) << " more\n";
  std::cout << "  compared: " << d.floats_compared << " floats, " << d.integers_compared
            << " integers; max abs error " << d.max_abs_error
            << (d.max_abs_pointer.empty() ? "" : " at " + d.max_abs_pointer) << ", max rel error "
            << d.max_rel_error << "\n";
  return code;
}

}  // namespace

bool write_heat_map(const std::string& path, const image::Image& heat, const std::string& what,
                    std::string* note) {
  try {
    image::write_png(path, heat, image::PngEncoding::kDisplay);
    *note = "heat map: " + path + " (" + what + ")";
    return true;
  } catch (const std::exception& e) {
    std::cerr << "glint diff: cannot write heat map " << path << ": " << e.what() << "\n";
    *note = "heat map not written";
    return false;
  }
}

void decode_for_diff(image::Image& im, const std::string& path, bool decode) {
  if (!decode || !has_extension(path, ".png")) return;
  for (const char* name : {"R", "G", "B"}) {
    const int c = im.channel_index(name);
    if (c < 0) continue;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        im.at(x, y, c) = static_cast<float>(image::srgb_decode(im.at(x, y, c)));
  }
}

namespace {

int run(const Args& args) {
  {
    const auto& files = args.positional();
    const bool ja = has_extension(files[0], ".json"), jb = has_extension(files[1], ".json");
    if (ja && jb) return run_json(args);
    if (ja != jb)
      throw UsageError("glint diff: " + files[ja ? 0 : 1] +
                       " is a JSON document and the other an image: compare like with like");
    if (args.has("--abs") || args.has("--rel"))
      throw UsageError("glint diff: --abs and --rel are for JSON documents");
  }
  bool decode = false;
  if (auto d = args.get("--decode")) {
    if (*d != "srgb") throw UsageError("glint diff: --decode takes 'srgb', got '" + *d + "'");
    decode = true;
  }
  {
    const auto& files = args.positional();
    const bool pa = has_extension(files[0], ".png"), pb = has_extension(files[1], ".png");
    if (pa != pb && !decode)
      throw UsageError("glint diff: " + files[pa ? 0 : 1] +
                       " is an 8-bit sRGB PNG (display codes) and " + files[pa ? 1 : 0] +
                       " is not: compared as raw values they differ by the sRGB curve; "
                       "give --decode srgb to compare it as linear values");
  }
  const std::string metric = args.get_or("--metric", "pixel");
  if (metric != "pixel" && metric != "flip")
    throw UsageError("glint diff: --metric takes 'pixel' or 'flip', got '" + metric + "'");
  if (metric == "pixel")
    for (const char* flip_only :
         {"--ppd", "--exposure", "--fail-flip-mean", "--fail-flip-p95", "--threads"})
      if (args.has(flip_only))
        throw UsageError(std::string("glint diff: ") + flip_only + " is for --metric flip");
  const auto heat_path = args.get("-o");
  if (heat_path) {
    // The heat map must not replace an image it is made from.
    namespace fs = std::filesystem;
    auto resolved = [](const fs::path& p) {
      std::error_code ec;
      const fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
      return ec ? fs::absolute(p).lexically_normal() : r;
    };
    for (const auto& input : args.positional())
      if (resolved(*heat_path) == resolved(input))
        throw UsageError("glint diff: -o " + *heat_path + " would overwrite the input " + input);
  }
  if (metric == "flip") return run_flip_diff(args, decode, heat_path);
  diff::DiffThresholds t;
  t.fail = parse_number(args, "--fail", t.fail);
  t.failrel = parse_number(args, "--failrel", t.failrel);
  t.failpercent = parse_number(args, "--failpercent", t.failpercent);
  t.hardfail = parse_number(args, "--hardfail", t.hardfail);
  t.warn = parse_number(args, "--warn", t.warn);
  t.warnrel = parse_number(args, "--warnrel", t.warnrel);
  t.warnpercent = parse_number(args, "--warnpercent", t.warnpercent);
  t.hardwarn = parse_number(args, "--hardwarn", t.hardwarn);
  if (auto list = args.get("--channels")) t.channels = split_list(*list);
  t.allow_nonfinite = args.has("--allow-nonfinite");
  const bool json = args.has("--json");
  const double heat_scale_given = parse_number(args, "--heat-scale", 0);
  if (args.has("--heat-scale") && !(heat_scale_given > 0 && std::isfinite(heat_scale_given)))
    throw UsageError("glint diff: --heat-scale must be a finite number > 0");
  try {
    diff::validate(t);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("glint diff: ") + e.what());
  }

  try {
    const auto& files = args.positional();
    diff::DiffResult r;
    try {
      image::ImagePair images = image::read_image_pair(files[0], files[1]);
      decode_for_diff(images.a, files[0], decode);
      decode_for_diff(images.b, files[1], decode);
      // The per-pixel errors only for the heat map.
      r = diff::diff_images(images.a, images.b, t,
                            heat_path ? diff::PixelErrors::kKeep : diff::PixelErrors::kSkip);
    } catch (const InputError& e) {
      r.verdict = diff::DiffResult::Verdict::kFileError;
      r.reason = e.what();
    }
    int code = diff::exit_code(r.verdict);

    std::string heat_note;  // "" or what happened to the heat map
    double heat_scale = 0;
    bool heat_written = false;
    if (heat_path) {
      if (r.verdict == diff::DiffResult::Verdict::kMismatch ||
          r.verdict == diff::DiffResult::Verdict::kFileError) {
        heat_note = "no heat map: the images were not compared";
      } else {
        heat_scale = args.has("--heat-scale") ? heat_scale_given : diff::default_heat_scale(r);
        std::ostringstream scale;
        scale.precision(9);
        scale << heat_scale;
        heat_written =
            write_heat_map(*heat_path, diff::diff_heat_map(r, heat_scale),
                           "inferno, 0 at black .. " + scale.str() + " at the top", &heat_note);
        if (!heat_written) code = diff::exit_code(diff::DiffResult::Verdict::kFileError);
      }
    }

    if (json) {
      auto j = nlohmann::json::parse(diff::to_json(r, t));
      if (heat_path)
        j["heat_map"] = {{"path", *heat_path},
                         {"written", heat_written},
                         {"map", "inferno"},
                         {"scale", heat_scale}};
      j["exit_code"] = code;
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << diff::to_text(r, t);
      if (!heat_note.empty()) std::cout << "  " << heat_note << "\n";
    }
    return code;
  } catch (const std::exception& e) {
    // Never let an internal error read as pass (0) or warn (5).
    std::cerr << "glint diff: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace
const Command kDiffCommand{&kSpec, run};
}  // namespace glint::cli
