#include "glint/diff/diff_images.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "glint/core/error.h"
#include "glint/core/format_number.h"
#include "glint/image/read_image.h"

namespace glint::diff {

namespace {

using Verdict = DiffResult::Verdict;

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
      throw std::invalid_argument(std::string(name) + " must be in [0, " + format_number(max, 9) +
                                  "], got " + format_number(v, 9));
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

DiffResult diff_images(const image::Image& a, const image::Image& b, const DiffThresholds& t) {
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

  // Gather the compared channels of both, in the same order, for the figures; non-finite
  // pairs enter as 0 vs 0 and are judged here instead.
  std::vector<float> va(static_cast<std::size_t>(r.pixels) * nc), vb(va.size());
  int64_t offending = 0;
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
          va[p * nc + k] = vb[p * nc + k] = 0.0f;
          continue;
        }
        va[p * nc + k] = fa;
        vb[p * nc + k] = fb;
        const double da = fa, db = fb, d = std::fabs(da - db);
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

  // The figures. Summed as OpenImageIO 2.4's ImageBufAlgo::compare summed them when glint
  // called it, so they are the same to the bit: per value d = |a - b| in float, widened to
  // double; sums of d and d^2 per batch of 4096 pixels, batches added into the totals in
  // order; the maximum is the first largest d in row-major, channel-minor order.
  constexpr int64_t kBatch = 4096;
  double total = 0, total_sq = 0, max_d = 0;
  std::size_t max_i = 0;
  for (int64_t p0 = 0; p0 < r.pixels; p0 += kBatch) {
    double batch = 0, batch_sq = 0;
    const std::size_t end = static_cast<std::size_t>(std::min(p0 + kBatch, r.pixels)) * nc;
    for (std::size_t i = static_cast<std::size_t>(p0) * nc; i < end; ++i) {
      // The float difference, as compare's; in double where it overflows (+-3.4e38 apart).
      const float df = std::fabs(va[i] - vb[i]);
      const double d = std::isfinite(df) ? double(df) : std::fabs(double(va[i]) - double(vb[i]));
      batch += d;
      batch_sq += d * d;
      if (!(d <= max_d)) max_d = d, max_i = i;
    }
    total += batch;
    total_sq += batch_sq;
  }
  const double n_values = static_cast<double>(r.pixels * nc);
  r.mean_error = total / n_values;
  r.rms_error = std::sqrt(total_sq / n_values);
  r.psnr = r.rms_error > 0 ? 20.0 * std::log10(1.0 / r.rms_error)
                           : std::numeric_limits<double>::infinity();
  r.max_error = max_d;
  if (max_d > 0) {
    const std::size_t p = max_i / nc;
    r.max_x = static_cast<int>(p % a.width), r.max_y = static_cast<int>(p / a.width);
    r.max_channel = names[max_i % nc];
    r.max_a = va[max_i], r.max_b = vb[max_i];
  }

  // The verdict: non-finite values, then hard limits, then percentages; fail before warn.
  const auto too_many = [&](int64_t n, double percent) { return 100.0 * n > percent * r.pixels; };
  std::ostringstream why;
  if (offending > 0) {
    r.verdict = Verdict::kFail;
    why << "non-finite values (A has " << r.nonfinite_a << ", B has " << r.nonfinite_b << ", "
        << r.nonfinite_unmatched << " unmatched" << (t.allow_nonfinite ? "" : ", none allowed")
        << "); first at (" << r.first_nonfinite_x << ", " << r.first_nonfinite_y << ") channel "
        << r.first_nonfinite_channel << ": A = " << format_number(first_a, 9)
        << ", B = " << format_number(first_b, 9);
  } else if (r.pixels_over_hardfail > 0) {
    r.verdict = Verdict::kFail;
    why << pixels_phrase(r.pixels_over_hardfail, r.pixels) << " over hardfail "
        << format_number(t.hardfail, 9);
  } else if (too_many(r.pixels_over_fail, t.failpercent)) {
    r.verdict = Verdict::kFail;
    why << pixels_phrase(r.pixels_over_fail, r.pixels) << " over fail " << format_number(t.fail, 9)
        << (t.failrel > 0 ? " and failrel " + format_number(t.failrel, 9) : "")
        << (t.failpercent > 0 ? ", more than the " + format_number(t.failpercent, 9) + "% allowed"
                              : "");
  } else if (r.pixels_over_hardwarn > 0) {
    r.verdict = Verdict::kWarn;
    why << pixels_phrase(r.pixels_over_hardwarn, r.pixels) << " over hardwarn "
        << format_number(t.hardwarn, 9);
  } else if (too_many(r.pixels_over_warn, t.warnpercent)) {
    r.verdict = Verdict::kWarn;
    why << pixels_phrase(r.pixels_over_warn, r.pixels) << " over warn " << format_number(t.warn, 9)
        << (t.warnrel > 0 ? " and warnrel " + format_number(t.warnrel, 9) : "")
        << (t.warnpercent > 0 ? ", more than the " + format_number(t.warnpercent, 9) + "% allowed"
                              : "");
  }
  r.reason = why.str();
  return r;
}

DiffResult diff_files(const std::filesystem::path& a, const std::filesystem::path& b,
                      const DiffThresholds& thresholds) {
  validate(thresholds);
  image::Image ia, ib;
  try {
    ia = image::read_image(a);
    ib = image::read_image(b);
  } catch (const InputError& e) {
    DiffResult r;
    r.verdict = Verdict::kFileError;
    r.reason = e.what();
    return r;
  }
  return diff_images(ia, ib, thresholds);
}

}  // namespace glint::diff
