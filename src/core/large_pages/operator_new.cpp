// Replaces the global operator new / delete of the executables that link glint_large_pages
// (glint and the test programs): a block of 256 KiB or more is 2 MiB-aligned, rounded up to
// whole 2 MiB pages and advised for transparent huge pages (Linux's MADV_HUGEPAGE; a hint, a
// no-op where THP is off, and left out on other systems). Smaller blocks are plain malloc.
//
// Why: first touching a fresh 4 KiB page is a page fault, and on the VM glint is measured on
// each one costs about 11 us (a paravirtualised fault): 8 MiB of new memory took 22 to 40 ms to
// touch with 4 KiB pages, 0.5 to 4 ms with 2 MiB pages. The curvature stage's tables and
// outputs on a 50k-face mesh (7.5 MB in a dozen blocks of 0.2 to 3.7 MB) spent a third of its
// time faulting. The price: a block of 256 KiB occupies a whole 2 MiB page once touched, so
// memory use can grow by up to 2 MiB per live large block (a few dozen in a glint run).
//
// Only where memory comes from changes: no result depends on it. Every block comes from the
// malloc family, so every delete is std::free.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kLargeBlock = std::size_t{256} << 10;

std::size_t round_up(std::size_t n, std::size_t multiple) {
  return (n + multiple - 1) / multiple * multiple;
}

void* try_allocate(std::size_t size, std::size_t alignment) {
  if (size >= kLargeBlock && size <= SIZE_MAX - kHugePage) {
    const std::size_t rounded = round_up(size, kHugePage);
    if (void* p = std::aligned_alloc(kHugePage, rounded)) {
#if defined(MADV_HUGEPAGE)
      madvise(p, rounded, MADV_HUGEPAGE);  // before the first touch: untouched pages only
#endif
      return p;
    }
  }
  if (size == 0) size = 1;
  if (alignment <= alignof(std::max_align_t)) return std::malloc(size);
  return std::aligned_alloc(alignment, round_up(size, alignment));
}

// The standard's loop: call the new-handler until the allocation succeeds, or throw.
void* allocate(std::size_t size, std::size_t alignment) {
  for (;;) {
    if (void* p = try_allocate(size, alignment)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

void* allocate_nothrow(std::size_t size, std::size_t alignment) noexcept {
  try {
    return allocate(size, alignment);
  } catch (...) {
    return nullptr;
  }
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n, 0); }
void* operator new[](std::size_t n) { return allocate(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) { return allocate(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate(n, std::size_t(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate_nothrow(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return allocate_nothrow(n, 0);
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate_nothrow(n, std::size_t(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate_nothrow(n, std::size_t(a));
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
