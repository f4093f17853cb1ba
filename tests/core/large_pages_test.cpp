// The global operator new of src/core/large_pages/operator_new.cpp, linked into this test
// program as into glint: large blocks on 2 MiB boundaries (where transparent huge pages can
// back them), every alignment request honoured, failures reported the standard way.
#include <doctest/doctest.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <vector>

namespace {
uintptr_t address(const void* p) { return reinterpret_cast<uintptr_t>(p); }
constexpr uintptr_t kHugePage = uintptr_t{2} << 20;
}  // namespace

TEST_CASE("operator new puts blocks of 256 KiB and more on 2 MiB boundaries") {
  for (size_t bytes :
       {size_t{256} << 10, size_t{1} << 20, (size_t{3} << 20) + 5, size_t{64} << 20}) {
    std::vector<char> v(bytes, 1);
    INFO(bytes << " bytes");
    CHECK(address(v.data()) % kHugePage == 0);
    CHECK(v[bytes - 1] == 1);  // the whole block is usable
  }
  std::unique_ptr<double[]> a(new double[1 << 20]);
  CHECK(address(a.get()) % kHugePage == 0);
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
