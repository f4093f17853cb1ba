// Replaces the global operator new / delete of the executables that link glint_large_pages
// (glint and the test programs), so that large blocks live on transparent huge pages
// (Linux's MADV_HUGEPAGE; a hint, a no-op where THP is off, and left out on other systems):
// - 1 MiB and more: 2 MiB-aligned, rounded up to whole 2 MiB pages, advised;
// - 256 KiB to 1 MiB: packed into shared 2 MiB regions of one reserved address range
//   (MediumArena below), reused once all their blocks are gone;
// - smaller: plain malloc.
//
// Why: first touching a fresh 4 KiB page is a page fault, and on the VM glint is measured on
// each one costs about 11 us (a paravirtualised fault): 8 MiB of new memory took 22 to 40 ms to
// touch with 4 KiB pages, 0.5 to 4 ms with 2 MiB pages. The curvature stage's tables and
// outputs on a 50k-face mesh (7.5 MB in a dozen blocks of 0.2 to 3.7 MB) spent a third of its
// time faulting. Packing the medium blocks halved the huge pages a `glint curvature` run takes
// (21 -> 11) and the cost of its outputs when fresh pages are slow to come (12-13 -> 5 ms).
// The price: up to 2 MiB per live large block, and the medium regions' peak stays mapped.
//
// Only where memory comes from changes: no result depends on it.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <type_traits>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kMediumBlock = std::size_t{256} << 10;  // medium: [256 KiB, 1 MiB)
constexpr std::size_t kLargeBlock = std::size_t{1} << 20;     // large: 1 MiB and more

std::size_t round_up(std::size_t n, std::size_t multiple) {
  return (n + multiple - 1) / multiple * multiple;
}

#if defined(__linux__) && defined(MADV_HUGEPAGE)
// Medium blocks packed into 2 MiB regions of one reserved address range, so that a few of them
// share a huge page instead of each taking a whole one. A region counts its live blocks; when
// the count drops to zero the region is reused (its pages stay mapped: reuse costs no fault).
// Regions are never returned to the system, so the range holds at most the peak of medium
// blocks alive at once, rounded up to whole regions. Whether a pointer is the arena's is one
// range check, so ordinary deletes pay two compares.
class MediumArena {
 public:
  void* allocate(std::size_t size, std::size_t alignment) {
    if (alignment > kHugePage) return nullptr;
    const std::size_t align = alignment > 64 ? alignment : 64;
    const std::size_t bytes = round_up(size, 64);
    std::lock_guard<std::mutex> lock(mutex_);
    char* base = base_.load(std::memory_order_relaxed);
    if (base == nullptr) {
      if (disabled_ || !reserve()) return nullptr;
      base = base_.load(std::memory_order_relaxed);
    }
    std::size_t offset = round_up(offset_, align);
    if (current_ < 0 || offset + bytes > kHugePage) {
      if (current_ >= 0 && live_[current_] == 0) free_[free_count_++] = current_;
      current_ = -1;
      if (free_count_ > 0) {
        current_ = free_[--free_count_];
      } else if (used_ < kRegions) {
        char* region = base + std::size_t(used_) * kHugePage;
        if (mprotect(region, kHugePage, PROT_READ | PROT_WRITE) != 0) return nullptr;
        madvise(region, kHugePage, MADV_HUGEPAGE);
        current_ = used_++;
      } else {
        return nullptr;  // range full: the caller falls back to malloc
      }
      offset = 0;
    }
    offset_ = offset + bytes;
    ++live_[current_];
    return base + std::size_t(current_) * kHugePage + offset;
  }

  bool owns(const void* p) const {
    const char* base = base_.load(std::memory_order_acquire);
    const char* q = static_cast<const char*>(p);
    return base != nullptr && q >= base && q < base + kRange;
  }

  void release(void* p) {
    const char* base = base_.load(std::memory_order_relaxed);
    const int32_t r = int32_t(std::size_t(static_cast<char*>(p) - base) / kHugePage);
    std::lock_guard<std::mutex> lock(mutex_);
    if (--live_[r] > 0) return;
    if (r == current_)
      offset_ = 0;  // empty: bump from the start again
    else
      free_[free_count_++] = r;
  }

 private:
  static constexpr std::size_t kRange = std::size_t{64} << 30;  // address space only
  static constexpr int32_t kRegions = int32_t(kRange / kHugePage);

  bool reserve() {
    void* p = mmap(nullptr, kRange + kHugePage, PROT_NONE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) {
      disabled_ = true;
      return false;
    }
    char* aligned = reinterpret_cast<char*>(round_up(reinterpret_cast<std::size_t>(p), kHugePage));
    base_.store(aligned, std::memory_order_release);
    return true;
  }

  std::atomic<char*> base_{nullptr};
  std::mutex mutex_;
  bool disabled_ = false;
  int32_t current_ = -1;  // the region being filled
  std::size_t offset_ = 0;
  int32_t used_ = 0;  // regions made readable so far
  int32_t free_count_ = 0;
  int32_t live_[kRegions] = {};  // live blocks per region
  int32_t free_[kRegions] = {};  // empty regions, not the current one
};

// Constant-initialised and trivially destructible: it exists before any dynamic initialiser
// runs and after every static destructor (which may still delete medium blocks), and its
// tables sit in zero pages until used.
static_assert(std::is_trivially_destructible_v<MediumArena>);
constinit MediumArena the_medium_arena;
MediumArena& medium_arena() { return the_medium_arena; }
#endif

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
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (size >= kMediumBlock && size < kLargeBlock)
    if (void* p = medium_arena().allocate(size, alignment)) return p;
#endif
  if (size == 0) size = 1;
  if (alignment <= alignof(std::max_align_t)) return std::malloc(size);
  return std::aligned_alloc(alignment, round_up(size, alignment));
}

void release(void* p) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (medium_arena().owns(p)) {
    medium_arena().release(p);
    return;
  }
#endif
  std::free(p);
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

void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
