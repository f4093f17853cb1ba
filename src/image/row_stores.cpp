#include "glint/image/row_stores.h"

#include <atomic>

#include "image/wide_stores.h"

namespace glint::image {

void store_fence() {
#if defined(__SSE2__)
  _mm_sfence();
#else
  std::atomic_thread_fence(std::memory_order_seq_cst);
#endif
}

}  // namespace glint::image
