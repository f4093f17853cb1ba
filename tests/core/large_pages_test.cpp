// The global operator new of src/core/large_pages/operator_new.cpp, linked into this test
// program as into glint: large blocks on 2 MiB boundaries (where transparent huge pages can
// back them), medium blocks packed into shared 2 MiB regions and reused, every alignment
// request honoured, failures reported the standard way.
#include <doctest/doctest.h>

// A sanitizer build links no large-page operator new (CMakeLists.txt, GLINT_SANITIZE).
#ifndef GLINT_SANITIZE

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <random>
#include <thread>
#include <vector>

namespace {
uintptr_t address(const void* p) { return reinterpret_cast<uintptr_t>(p); }
constexpr uintptr_t kHugePage = uintptr_t{2} << 20;
}  // namespace

TEST_CASE("operator new puts blocks of 1 MiB and more on 2 MiB boundaries") {
  for (size_t bytes : {size_t{1} << 20, (size_t{3} << 20) + 5, size_t{64} << 20}) {
    std::vector<char> v(bytes, 1);
    INFO(bytes << " bytes");
    CHECK(address(v.data()) % kHugePage == 0);
    CHECK(v[bytes - 1] == 1);  // the whole block is usable
  }
  std::unique_ptr<double[]> a(new double[1 << 20]);
  CHECK(address(a.get()) % kHugePage == 0);
}

TEST_CASE("operator new packs live blocks of 256 KiB to 1 MiB into shared 2 MiB regions") {
  // Three live 600 KB blocks fit one 2 MiB region: they share its huge page.
  std::vector<std::unique_ptr<char[]>> blocks;
  for (int i = 0; i < 3; ++i) blocks.emplace_back(new char[600000]);
  const uintptr_t region = address(blocks[0].get()) / kHugePage;
  for (const auto& b : blocks) CHECK(address(b.get()) / kHugePage == region);
  CHECK(address(blocks[1].get()) - address(blocks[0].get()) >= 600000);  // no overlap
  CHECK(address(blocks[2].get()) - address(blocks[1].get()) >= 600000);
  // A fourth does not fit: the next region.
  std::unique_ptr<char[]> fourth(new char[600000]);
  CHECK(address(fourth.get()) / kHugePage != region);
  // When every block of a region is gone, the region is used again from its start (its pages
  // are already there): the current region first.
  const uintptr_t fourth_address = address(fourth.get());
  blocks.clear();
  fourth.reset();
  std::unique_ptr<char[]> again(new char[300000]);
  CHECK(address(again.get()) == fourth_address);
  // Explicit alignments inside a region.
  for (size_t align : {size_t{4096}, size_t{1} << 16}) {
    void* p = ::operator new(300000, std::align_val_t(align));
    CHECK(address(p) % align == 0);
    ::operator delete(p, std::align_val_t(align));
  }
}

TEST_CASE("operator new: medium blocks from several threads never overlap") {
  // Each thread allocates and frees 256 KiB..1 MiB blocks, fills each with its own pattern
  // and checks the pattern before freeing: two blocks handed out twice would overwrite each
  // other's pattern.
  std::atomic<int> bad{0};
  auto work = [&](int seed) {
    std::mt19937 rng{uint32_t(seed)};
    std::uniform_int_distribution<size_t> size(size_t{256} << 10, (size_t{1} << 20) - 1);
    std::vector<std::pair<std::unique_ptr<uint32_t[]>, size_t>> live;
    for (int i = 0; i < 400; ++i) {
      if (live.size() < 6 || rng() % 2) {
        const size_t n = size(rng) / 4;
        std::unique_ptr<uint32_t[]> b(new uint32_t[n]);
        for (size_t k = 0; k < n; k += 1024) b[k] = uint32_t(seed * 1000003 + i);
        b[n - 1] = uint32_t(seed * 1000003 + i);
        live.emplace_back(std::move(b), n);
      } else {
        const size_t j = rng() % live.size();
        auto& [b, n] = live[j];
        const uint32_t tag = b[0];
        for (size_t k = 0; k < n; k += 1024) bad += b[k] != tag;
        bad += b[n - 1] != tag;
        live.erase(live.begin() + long(j));
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) threads.emplace_back(work, t + 1);
  for (auto& t : threads) t.join();
  CHECK(bad.load() == 0);
}

TEST_CASE("operator new: small blocks and explicit alignments") {
  std::vector<std::unique_ptr<int>> small;
  for (int i = 0; i < 100; ++i) small.push_back(std::make_unique<int>(i));
  for (int i = 0; i < 100; ++i) CHECK(*small[size_t(i)] == i);
  for (size_t align : {size_t{64}, size_t{4096}, size_t{1} << 16}) {
    for (size_t bytes : {size_t{1}, size_t{100}, size_t{300} << 10}) {
      void* p = ::operator new(bytes, std::align_val_t(align));
      CHECK(address(p) % align == 0);
      ::operator delete(p, std::align_val_t(align));
    }
  }
  void* zero = ::operator new(0);  // a unique non-null pointer
  CHECK(zero != nullptr);
  ::operator delete(zero);
}

TEST_CASE("operator new: an impossible size throws bad_alloc, the nothrow form returns null") {
  const size_t huge = std::numeric_limits<size_t>::max() / 2;
  CHECK_THROWS_AS(static_cast<void>(::operator new(huge)), std::bad_alloc);
  CHECK(::operator new(huge, std::nothrow) == nullptr);
  CHECK(::operator new[](huge, std::align_val_t(64), std::nothrow) == nullptr);
}

#endif  // GLINT_SANITIZE
