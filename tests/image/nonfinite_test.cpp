// The image rows' copy with its non-finite scan, and their fill.
#include <doctest/doctest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <vector>

#include "glint/image/fill_pixels.h"
#include "glint/image/nonfinite.h"

using glint::VectorIsa;
using glint::image::copy_and_find_nonfinite;

namespace {

// Both builds of the scan, where the CPU has the wide one.
std::vector<VectorIsa> isas() {
  std::vector<VectorIsa> all = {VectorIsa::kBaseline};
  if (glint::best_vector_isa() == VectorIsa::kAvx2) all.push_back(VectorIsa::kAvx2);
  return all;
}

float from_bits(uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}

}  // namespace

TEST_CASE("copy_and_find_nonfinite: every kind of NaN and Inf, at every position, is found") {
  const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                       -std::numeric_limits<float>::quiet_NaN(),
                       std::numeric_limits<float>::signaling_NaN(),
                       from_bits(0x7f800001u),  // the smallest-payload NaN
                       from_bits(0xffffffffu),
                       std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity()};
  // Lengths around the 4- and 8-wide loops' edges, so that the tail and every lane are tried.
  for (VectorIsa isa : isas()) {
    for (size_t n : {1, 3, 4, 5, 7, 8, 9, 13, 16, 17, 64}) {
      for (size_t at = 0; at < n; ++at) {
        for (float b : bad) {
          std::vector<float> src(n, 0.5f), dst(n, 7.0f);
          src[at] = b;
          CHECK(copy_and_find_nonfinite(src.data(), dst.data(), n, isa));
          CHECK(copy_and_find_nonfinite(src.data(), nullptr, n, isa));
          CHECK(std::memcmp(src.data(), dst.data(), n * sizeof(float)) == 0);  // bits copied
        }
      }
    }
  }
}

TEST_CASE("copy_and_find_nonfinite: finite extremes pass and are copied bit for bit") {
  const float good[] = {0.0f,
                        -0.0f,
                        FLT_MIN,
                        -FLT_MIN,
                        FLT_MAX,
                        -FLT_MAX,
                        from_bits(1u),  // the smallest denormal
                        from_bits(0x807fffffu),
                        1.0f,
                        -3.5f,
                        1e30f};
  for (VectorIsa isa : isas()) {
    for (size_t n : {0, 1, 4, 8, 11, 33}) {
      std::vector<float> src(n), dst(n + 1, 9.0f);
      for (size_t i = 0; i < n; ++i) src[i] = good[i % (sizeof good / sizeof good[0])];
      CHECK_FALSE(copy_and_find_nonfinite(src.data(), dst.data(), n, isa));
      // (memcmp of an empty vector's null data() is undefined, UBSan says; nothing to compare)
      if (n > 0) CHECK(std::memcmp(src.data(), dst.data(), n * sizeof(float)) == 0);
      CHECK(dst[n] == 9.0f);  // nothing past the end
    }
  }
}

TEST_CASE("fill_pixels: every pixel of the row gets the value's bits, and nothing beside it") {
  // A NaN with a payload and a negative zero: a copy of bits, not of values.
  const float rgba[4] = {from_bits(0x7fc01234u), -0.0f, FLT_MAX, from_bits(1u)};
  for (VectorIsa isa : isas()) {
    for (size_t n : {0, 1, 2, 3, 5, 8, 63, 64}) {
      // Row at offset 4 of a buffer with a guard pixel on either side.
      std::vector<float> buf(4 * (n + 2), 5.0f);
      glint::image::fill_pixels(buf.data() + 4, n, rgba, isa);
      for (size_t i = 0; i < n + 2; ++i)
        for (int k = 0; k < 4; ++k) {
          const bool inside = i >= 1 && i <= n;
          uint32_t got, want;
          const float expect = inside ? rgba[k] : 5.0f;
          std::memcpy(&got, &buf[4 * i + size_t(k)], 4);
          std::memcpy(&want, &expect, 4);
          CHECK(got == want);
        }
    }
  }
}

TEST_CASE("streaming row stores: the same bits as cached ones, at every alignment and length") {
  // Rows that start at every float offset of a 64-byte line (the streaming loops begin at the
  // first 32- or 16-byte boundary), lengths around the loops' edges, a guard on either side;
  // the copy's non-finite answer at every position.
  using glint::image::RowStores;
  const float rgba[4] = {from_bits(0x7fc01234u), -0.0f, FLT_MAX, from_bits(1u)};
  const float bad = std::numeric_limits<float>::quiet_NaN();
  for (VectorIsa isa : isas()) {
    for (size_t offset = 0; offset < 16; ++offset) {
      for (size_t n : {0, 1, 2, 3, 5, 7, 8, 9, 15, 16, 17, 31, 64, 257}) {
        alignas(64) static float buf[2][4 * 300];
        for (int k = 0; k < 2; ++k) std::fill(std::begin(buf[k]), std::end(buf[k]), 5.0f);
        // The fill, in pixels (a row starts on a float boundary, as an image's rows do).
        const size_t pixels = n / 4 + 1;
        glint::image::fill_pixels(buf[0] + offset, pixels, rgba, isa, RowStores::kCached);
        glint::image::fill_pixels(buf[1] + offset, pixels, rgba, isa, RowStores::kStreaming);
        glint::image::store_fence();
        INFO("isa " << int(isa) << ", offset " << offset << ", n " << n);
        CHECK(std::memcmp(buf[0], buf[1], sizeof buf[0]) == 0);
        uint32_t first;
        std::memcpy(&first, &buf[1][offset], sizeof first);
        CHECK(first == 0x7fc01234u);
        CHECK(buf[1][offset + 4 * pixels] == 5.0f);
        if (offset > 0) CHECK(buf[1][offset - 1] == 5.0f);
        // The copy, finite values and then one NaN at each position.
        std::vector<float> src(n);
        for (size_t i = 0; i < n; ++i) src[i] = float(i) * 0.25f - 3.0f;
        for (int k = 0; k < 2; ++k) std::fill(std::begin(buf[k]), std::end(buf[k]), 5.0f);
        CHECK_FALSE(
            copy_and_find_nonfinite(src.data(), buf[1] + offset, n, isa, RowStores::kStreaming));
        glint::image::store_fence();
        if (n > 0) CHECK(std::memcmp(src.data(), buf[1] + offset, n * sizeof(float)) == 0);
        CHECK(buf[1][offset + n] == 5.0f);
        if (offset > 0) CHECK(buf[1][offset - 1] == 5.0f);
        for (size_t at = 0; at < n; ++at) {
          std::vector<float> with_bad = src;
          with_bad[at] = bad;
          CHECK(copy_and_find_nonfinite(with_bad.data(), buf[1] + offset, n, isa,
                                        RowStores::kStreaming));
        }
        glint::image::store_fence();
      }
    }
  }
}

TEST_CASE("row_stores_for: images from kStreamingImageBytes on are streamed") {
  using glint::image::row_stores_for;
  using glint::image::RowStores;
  CHECK(row_stores_for(size_t(512) * 512 * 16) == RowStores::kCached);  // 4 MiB
  CHECK(row_stores_for(glint::image::kStreamingImageBytes - 1) == RowStores::kCached);
  CHECK(row_stores_for(glint::image::kStreamingImageBytes) == RowStores::kStreaming);
  CHECK(row_stores_for(size_t(1024) * 1024 * 16) == RowStores::kStreaming);  // 16 MiB
}
