// glint diff A B -- compare two images (glint/diff/diff_images.h has the exact semantics).
//
// Exit codes (glint diff's own, idiff's where they overlap):
//   0 pass, 1 warn, 2 fail, 3 size or channel mismatch, 4 file error (A or B missing or
//   unreadable, or the -o heat map cannot be written).
// A usage error (unknown option, bad number) also exits 2, as for every glint command: it
// coincides with "fail", which is the safe reading -- it never looks like a pass. An
// unexpected internal error exits 2 for the same reason (not 1, which would read as warn).
// Text on stdout: the verdict line first, then the figures; --json prints one JSON object
// instead. -o writes a PNG heat map of the per-pixel max-channel error.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "glint/diff/diff_images.h"
#include "glint/diff/diff_report.h"
#include "glint/image/write_image.h"

namespace glint::cli {
namespace {

const CommandSpec kSpec{
    "diff",
    "A B [--fail T] [--failrel R] [--failpercent P] [--hardfail H] [--warn T] ... [-o heat.png]",
    "compare two images: 0 pass, 1 warn, 2 fail, 3 size/channel mismatch, 4 file error",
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
    }};

double parse_number(const Args& args, const std::string& name, double fallback) {
  auto text = args.get(name);
  if (!text) return fallback;
  if (*text == "inf" || *text == "infinity") return DiffThresholds::kInf;
  double v = 0;
  const char* end = text->data() + text->size();
  auto [p, ec] = std::from_chars(text->data(), end, v);
  if (ec != std::errc() || p != end || !(v >= 0))
    throw UsageError("glint diff: " + name + " must be a number >= 0, got '" + *text + "'");
  return v;
}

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

int run(const Args& args) {
  DiffThresholds t;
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
  const double heat_scale_given = parse_number(args, "--heat-scale", 0);
  if (args.has("--heat-scale") && !(heat_scale_given > 0 && std::isfinite(heat_scale_given)))
    throw UsageError("glint diff: --heat-scale must be a finite number > 0");
  try {
    validate(t);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("glint diff: ") + e.what());
  }

  try {
    const auto& files = args.positional();
    const DiffResult r = diff_files(files[0], files[1], t);
    int code = exit_code(r.verdict);

    std::string heat_note;  // "" or what happened to the heat map
    double heat_scale = 0;
    bool heat_written = false;
    if (heat_path) {
      if (r.verdict == DiffResult::Verdict::kMismatch ||
          r.verdict == DiffResult::Verdict::kFileError) {
        heat_note = "no heat map: the images were not compared";
      } else {
        heat_scale = args.has("--heat-scale") ? heat_scale_given : default_heat_scale(r);
        try {
          write_png(*heat_path, diff_heat_map(r, heat_scale), PngEncoding::kDisplay);
          heat_written = true;
          heat_note = "heat map: " + *heat_path + " (inferno, 0 at black .. " + [&] {
            std::ostringstream s;
            s.precision(9);
            s << heat_scale;
            return s.str();
          }() + " at the top)";
        } catch (const std::exception& e) {
          std::cerr << "glint diff: cannot write heat map " << *heat_path << ": " << e.what()
                    << "\n";
          code = exit_code(DiffResult::Verdict::kFileError);
          heat_note = "heat map not written";
        }
      }
    }

    if (json) {
      auto j = nlohmann::json::parse(to_json(r, t));
      if (heat_path)
        j["heat_map"] = {{"path", *heat_path},
                         {"written", heat_written},
                         {"map", "inferno"},
                         {"scale", heat_scale}};
      j["exit_code"] = code;
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << to_text(r, t);
      if (!heat_note.empty()) std::cout << "  " << heat_note << "\n";
    }
    return code;
  } catch (const std::exception& e) {
    // Never let an internal error read as pass (0) or warn (1).
    std::cerr << "glint diff: error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace
const Command kDiffCommand{&kSpec, run};
}  // namespace glint::cli
