#include "glint/diff/diff_images.h"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "glint/core/error.h"
#include "glint/image/read_image.h"

namespace glint {

namespace {

using Verdict = DiffResult::Verdict;

std::string num(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s.empty() ? "(none)" : s;
}

// 0 finite, 1 NaN, 2 +Inf, 3 -Inf: two non-finite values "match" when their classes agree.
int nonfinite_class(float v) {
  if (std::isnan(v)) return 1;
  if (std::isinf(v)) return v > 0 ? 2 : 3;
  return 0;
}

bool over(double a, double b, double abs_threshold, double rel_threshold) {
  const double d = std::fabs(a - b);
  if (!(d > abs_threshold)) return false;
  return rel_threshold == 0 || d / ((std::fabs(a) + std::fabs(b)) / 2) > rel_threshold;
}

std::string pixels_phrase(int64_t n, int64_t total) {
  std::ostringstream s;
  s.precision(4);
  s << n << (n == 1 ? " pixel (" : " pixels (") << 100.0 * n / total << "%)";
  return s.str();
}

DiffResult mismatch(std::string reason) {
  DiffResult r;
  r.verdict = Verdict::kMismatch;
  r.reason = std::move(reason);
  return r;
}

}  // namespace

void validate(const DiffThresholds& t) {
  auto check = [](double v, const char* name, double max) {
    if (!(v >= 0) || v > max)
      throw std::invalid_argument(std::string(name) + " must be in [0, " + num(max) + "], got " +
                                  num(v));
  };
  const double inf = DiffThresholds::kInf;
  check(t.fail, "fail", inf), check(t.failrel, "failrel", inf);
  check(t.failpercent, "failpercent", 100), check(t.hardfail, "hardfail", inf);
  check(t.warn, "warn", inf), check(t.warnrel, "warnrel", inf);
  check(t.warnpercent, "warnpercent", 100), check(t.hardwarn, "hardwarn", inf);
  std::set<std::string> seen;
  for (const auto& c : t.channels) {
    if (c.empty()) throw std::invalid_argument("channels: empty channel name");
    if (!seen.insert(c).second) throw std::invalid_argument("channels: '" + c + "' given twice");
  }
}

DiffResult diff_images(const Image& a, const Image& b, const DiffThresholds& t) {
  validate(t);
  GLINT_CHECK(a.is_consistent() && b.is_consistent());
  if (a.width != b.width || a.height != b.height)
    return mismatch("size differs: A is " + std::to_string(a.width) + "x" +
                    std::to_string(a.height) + ", B is " + std::to_string(b.width) + "x" +
                    std::to_string(b.height));
  if (a.width == 0 || a.height == 0) return mismatch("empty images");

  // Channels by name: idx_a[k], idx_b[k] hold compared channel k.
  std::vector<std::string> names;
  if (t.channels.empty()) {
    std::vector<std::string> only_a, only_b;
    for (const auto& c : a.channels)
      if (b.channel_index(c) < 0) only_a.push_back(c);
    for (const auto& c : b.channels)
      if (a.channel_index(c) < 0) only_b.push_back(c);
    if (!only_a.empty() || !only_b.empty())
      return mismatch("channels differ: only in A: " + join(only_a) +
                      "; only in B: " + join(only_b));
    names = a.channels;
  } else {
    for (const auto& c : t.channels) {
      if (a.channel_index(c) < 0) return mismatch("channel " + c + " missing in A");
      if (b.channel_index(c) < 0) return mismatch("channel " + c + " missing in B");
    }
    names = t.channels;
  }
  if (names.empty()) return mismatch("no channels to compare");
  const int nc = static_cast<int>(names.size());
  std::vector<int> idx_a(nc), idx_b(nc);
  for (int k = 0; k < nc; ++k)
    idx_a[k] = a.channel_index(names[k]), idx_b[k] = b.channel_index(names[k]);

  DiffResult r;
  r.width = a.width;
  r.height = a.height;
  r.channels = names;
  r.pixels = static_cast<int64_t>(a.width) * a.height;
  r.pixel_error.assign(static_cast<std::size_t>(r.pixels), 0.0f);

  // Non-finite pairs enter the figures as 0 vs 0 and are judged here instead.
  int64_t offending = 0;
  // Sums of |a - b| and its square in double, in pixel order: two values near +-3.4e38 differ
  // by more than float holds, and the mean and RMS must stay finite (OpenImageIO's would not).
  double sum_error = 0, sum_squared = 0, max_error = 0;
  int max_x = 0, max_y = 0, max_k = 0;
  float first_a = 0, first_b = 0;  // the values at the first offending non-finite pair
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * a.width + x;
      bool p_fail = false, p_hardfail = false, p_warn = false, p_hardwarn = false;
      float p_error = 0;
      for (int k = 0; k < nc; ++k) {
        const float fa = a.at(x, y, idx_a[k]), fb = b.at(x, y, idx_b[k]);
        const int ca = nonfinite_class(fa), cb = nonfinite_class(fb);
        if (ca != 0 || cb != 0) {
          r.nonfinite_a += ca != 0;
          r.nonfinite_b += cb != 0;
          const bool matched = ca == cb;
          r.nonfinite_unmatched += !matched;
          if (!matched || !t.allow_nonfinite) {
            if (offending++ == 0)
              r.first_nonfinite_x = x, r.first_nonfinite_y = y,
              r.first_nonfinite_channel = names[k], first_a = fa, first_b = fb;
            p_error = std::numeric_limits<float>::infinity();
          }
          continue;
        }
        const double da = fa, db = fb, d = std::fabs(da - db);
        sum_error += d, sum_squared += d * d;
        if (d > max_error) max_error = d, max_x = x, max_y = y, max_k = k;  // the first largest
        if (static_cast<float>(d) > p_error) p_error = static_cast<float>(d);
        p_fail = p_fail || over(da, db, t.fail, t.failrel);
        p_warn = p_warn || over(da, db, t.warn, t.warnrel);
        p_hardfail = p_hardfail || d > t.hardfail;
        p_hardwarn = p_hardwarn || d > t.hardwarn;
      }
      r.pixel_error[p] = p_error;
      r.pixels_over_fail += p_fail, r.pixels_over_warn += p_warn;
      r.pixels_over_hardfail += p_hardfail, r.pixels_over_hardwarn += p_hardwarn;
    }

  const double values = static_cast<double>(r.pixels) * nc;
  r.mean_error = sum_error / values;
  r.rms_error = std::sqrt(sum_squared / values);
  r.psnr = r.rms_error > 0 ? 20.0 * std::log10(1.0 / r.rms_error)
                           : std::numeric_limits<double>::infinity();
  r.max_error = max_error;
  if (max_error > 0) {
    r.max_x = max_x, r.max_y = max_y, r.max_channel = names[max_k];
    r.max_a = a.at(max_x, max_y, idx_a[max_k]), r.max_b = b.at(max_x, max_y, idx_b[max_k]);
  }

  // The verdict: non-finite values, then hard limits, then percentages; fail before warn.
  const auto too_many = [&](int64_t n, double percent) { return 100.0 * n > percent * r.pixels; };
  std::ostringstream why;
  if (offending > 0) {
    r.verdict = Verdict::kFail;
    why << "non-finite values (A has " << r.nonfinite_a << ", B has " << r.nonfinite_b << ", "
        << r.nonfinite_unmatched << " unmatched" << (t.allow_nonfinite ? "" : ", none allowed")
        << "); first at (" << r.first_nonfinite_x << ", " << r.first_nonfinite_y << ") channel "
        << r.first_nonfinite_channel << ": A = " << num(first_a) << ", B = " << num(first_b);
  } else if (r.pixels_over_hardfail > 0) {
    r.verdict = Verdict::kFail;
    why << pixels_phrase(r.pixels_over_hardfail, r.pixels) << " over hardfail " << num(t.hardfail);
  } else if (too_many(r.pixels_over_fail, t.failpercent)) {
    r.verdict = Verdict::kFail;
    why << pixels_phrase(r.pixels_over_fail, r.pixels) << " over fail " << num(t.fail)
        << (t.failrel > 0 ? " and failrel " + num(t.failrel) : "")
        << (t.failpercent > 0 ? ", more than the " + num(t.failpercent) + "% allowed" : "");
  } else if (r.pixels_over_hardwarn > 0) {
    r.verdict = Verdict::kWarn;
    why << pixels_phrase(r.pixels_over_hardwarn, r.pixels) << " over hardwarn " << num(t.hardwarn);
  } else if (too_many(r.pixels_over_warn, t.warnpercent)) {
    r.verdict = Verdict::kWarn;
    why << pixels_phrase(r.pixels_over_warn, r.pixels) << " over warn " << num(t.warn)
        << (t.warnrel > 0 ? " and warnrel " + num(t.warnrel) : "")
        << (t.warnpercent > 0 ? ", more than the " + num(t.warnpercent) + "% allowed" : "");
  }
  r.reason = why.str();
  return r;
}

DiffResult diff_files(const std::filesystem::path& a, const std::filesystem::path& b,
                      const DiffThresholds& thresholds) {
  validate(thresholds);
  Image ia, ib;
  try {
    ia = read_image(a);
    ib = read_image(b);
  } catch (const InputError& e) {
    DiffResult r;
    r.verdict = Verdict::kFileError;
    r.reason = e.what();
    return r;
  }
  return diff_images(ia, ib, thresholds);
}

}  // namespace glint
