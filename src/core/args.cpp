#include "glint/core/args.h"

#include <cctype>
#include <charconv>
#include <sstream>
#include <tuple>

namespace glint {

namespace {
const OptionSpec* find_option(const CommandSpec& spec, const std::string& name) {
  for (const auto& o : spec.options)
    if (o.name == name) return &o;
  return nullptr;
}

// Whether path ends in ext (".exr"), in any case.
bool has_extension(const std::string& path, const std::string& ext) {
  if (path.size() < ext.size()) return false;
  for (size_t i = 0; i < ext.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(path[path.size() - ext.size() + i])) != ext[i])
      return false;
  return true;
}

bool parse_int(const std::string& text, long long& out) {
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && p == end && !text.empty();
}
}  // namespace

Args Args::parse(const CommandSpec& spec, int argc, char** argv, int first) {
  Args args;
  args.spec_ = &spec;
  const std::string prefix = spec.title() + ": ";
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      args.help_ = true;
      continue;
    }
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(a[1]) || a[1] == '.'))) {
      std::string name = a, value;
      bool inline_value = false;
      if (auto eq = a.find('='); eq != std::string::npos && a.rfind("--", 0) == 0) {
        name = a.substr(0, eq);
        value = a.substr(eq + 1);
        inline_value = true;
      }
      const OptionSpec* o = find_option(spec, name);
      if (!o)
        throw UsageError(prefix + "unknown option '" + name + "' (see " + spec.title() +
                         " --help)");
      if (o->value.empty()) {
        if (inline_value) throw UsageError(prefix + name + " takes no value");
        args.values_[name].push_back("");
        continue;
      }
      if (!inline_value) {
        if (i + 1 >= argc) throw UsageError(prefix + name + " needs a value (" + o->value + ")");
        value = argv[++i];
      }
      if (!o->extension.empty() && !has_extension(value, o->extension))
        throw UsageError(prefix + name + " " + value + ": the file is written as " +
                         o->extension.substr(1) + ", so its name must end in " + o->extension);
      auto& slot = args.values_[name];
      if (!slot.empty() && !o->repeatable) throw UsageError(prefix + name + " given twice");
      slot.push_back(value);
      continue;
    }
    args.positional_.push_back(a);
  }
  if (args.help_) return args;
  const int n = static_cast<int>(args.positional_.size());
  if (n < spec.min_positional)
    throw UsageError(prefix + "missing argument (usage: " + spec.title() + " " + spec.synopsis +
                     ")");
  if (n > spec.max_positional)
    throw UsageError(prefix + "unexpected argument '" + args.positional_[spec.max_positional] +
                     "'");
  return args;
}

std::optional<std::string> Args::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

const std::vector<std::string>& Args::all(const std::string& name) const {
  static const std::vector<std::string> none;  // immutable empty list
  auto it = values_.find(name);
  return it == values_.end() ? none : it->second;
}

std::string Args::get_or(const std::string& name, const std::string& fallback) const {
  return get(name).value_or(fallback);
}

int Args::get_int(const std::string& name, int fallback, int min, int max) const {
  auto v = get(name);
  if (!v) return fallback;
  long long x = 0;
  if (!parse_int(*v, x) || x < min || x > max)
    throw UsageError(spec_->title() + ": " + name + " must be an integer in [" +
                     std::to_string(min) + ", " + std::to_string(max) + "], got '" + *v + "'");
  return static_cast<int>(x);
}

std::string help_text(const CommandSpec& spec) {
  std::ostringstream s;
  s << "usage: " << spec.title() << " " << spec.synopsis << "\n\n" << spec.summary << "\n";
  if (!spec.options.empty()) s << "\noptions:\n";
  for (const auto& o : spec.options) {
    std::string left = "  " + o.name + (o.value.empty() ? "" : " " + o.value);
    if (left.size() < 24)
      left.resize(24, ' ');
    else
      left += "  ";
    s << left << o.help << "\n";
  }
  return s.str();
}

std::pair<int, int> parse_size(const std::string& option, const std::string& text) {
  auto x = text.find('x');
  long long w = 0, h = 0;
  if (x == std::string::npos || !parse_int(text.substr(0, x), w) ||
      !parse_int(text.substr(x + 1), h) || w < 1 || h < 1 || w > 16384 || h > 16384)
    throw UsageError(option + ": expected WxH with 1 <= W, H <= 16384, got '" + text + "'");
  return {static_cast<int>(w), static_cast<int>(h)};
}

std::pair<int, int> parse_frame_range(const std::string& option, const std::string& text) {
  auto c = text.find(':');
  long long a = 0, b = 0;
  bool ok = c == std::string::npos
                ? parse_int(text, a) && (b = a, true)
                : parse_int(text.substr(0, c), a) && parse_int(text.substr(c + 1), b);
  if (!ok || a < 0 || b < a || b > 1000000)
    throw UsageError(option + ": expected FRAME or FIRST:LAST with 0 <= FIRST <= LAST, got '" +
                     text + "'");
  return {static_cast<int>(a), static_cast<int>(b)};
}

FramePattern parse_frame_pattern(const std::string& pattern, const std::string& option,
                                 const std::string& command) {
  const auto pos = pattern.find('%');
  if (pos == std::string::npos || pattern.find('%', pos + 1) != std::string::npos)
    throw UsageError(command + ": " + option +
                     " must hold exactly one %d-style pattern with --frames");
  size_t end = pos + 1;
  FramePattern p;
  if (end < pattern.size() && pattern[end] == '0') p.zero_pad = true, ++end;
  const size_t digits = end;
  while (end < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[end]))) ++end;
  if (end >= pattern.size() || pattern[end] != 'd')
    throw UsageError(command + ": " + option + ": expected %d or %0Nd");
  // A file name holds at most 255 bytes: a wider field can only be a mistake.
  if (end - digits > 3 || (end > digits && std::stoul(pattern.substr(digits, end - digits)) > 255))
    throw UsageError(command + ": " + option + ": field width over 255");
  p.width = end > digits ? std::stoul(pattern.substr(digits, end - digits)) : 0;
  p.before = pattern.substr(0, pos);
  p.after = pattern.substr(end + 1);
  return p;
}

FrameRange parse_frames(const Args& args, int frame_count) {
  const std::string command = args.title();
  FrameRange frames;
  frames.range = args.has("--frames");
  if (frames.range) {
    if (args.has("--frame")) throw UsageError(command + ": give --frame or --frames, not both");
    std::tie(frames.first, frames.last) = parse_frame_range("--frames", *args.get("--frames"));
  } else {
    frames.first = frames.last = args.get_int("--frame", 0, 0, 1000000);
  }
  check_last_frame(command, frames.range ? "--frames" : "--frame", frames.last, frame_count);
  return frames;
}

void check_last_frame(const std::string& command, const std::string& option, int last,
                      int frame_count) {
  if (last < frame_count) return;
  throw UsageError(command + ": " + option + ": frame " + std::to_string(last) +
                   " is past the scene's last frame (" + std::to_string(frame_count) + " frame" +
                   (frame_count == 1 ? "" : "s") + ", 0 to " + std::to_string(frame_count - 1) +
                   ")");
}

FrameOutput::FrameOutput(const std::string& name, const std::string& option,
                         const FrameRange& frames, const std::string& command)
    : name_(name), option_(option) {
  if (frames.range) pattern_ = parse_frame_pattern(name, option, command);
}

std::string frame_path(const FramePattern& p, int frame) {
  std::string digits = std::to_string(frame);
  if (digits.size() < p.width) digits.insert(0, p.width - digits.size(), p.zero_pad ? '0' : ' ');
  return p.before + digits + p.after;
}

namespace {

// A path as the file system will resolve it, for comparing outputs with each other and
// with inputs (symbolic links in the existing part followed).
std::filesystem::path resolved(const std::filesystem::path& p) {
  std::error_code ec;
  auto r = std::filesystem::weakly_canonical(std::filesystem::absolute(p), ec);
  return ec ? std::filesystem::absolute(p).lexically_normal() : r;
}

}  // namespace

void OutputNames::claim(const std::filesystem::path& p, const std::string& what) {
  const auto [it, fresh] = outputs_.emplace(resolved(p), what);
  if (!fresh)
    throw UsageError(command_ + ": " + what + " and " + it->second + " are the same file " +
                     p.string());
  std::error_code ec;
  if (std::filesystem::is_directory(p, ec))
    throw UsageError(command_ + ": " + what + " " + p.string() + " is a directory");
}

void OutputNames::claim(const FrameOutput& output, const FrameRange& frames) {
  for (int f = frames.first; f <= frames.last; ++f)
    claim(output.path(f),
          frames.range ? output.option() + " (frame " + std::to_string(f) + ")" : output.option());
}

void OutputNames::check_inputs(
    const std::vector<std::pair<std::filesystem::path, std::string>>& inputs) const {
  for (const auto& [p, what] : inputs)
    if (auto it = outputs_.find(resolved(p)); it != outputs_.end())
      throw UsageError(command_ + ": " + it->second + " would overwrite " + what + " " +
                       p.string());
}

}  // namespace glint
