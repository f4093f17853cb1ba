// glint/core/scratch_pool.h -- per-worker scratch memory for parallel loops.
//
// A parallel loop over fixed chunks (core/parallel.h) needs scratch buffers, but one per
// chunk would allocate per chunk, and one per thread would tie a buffer to a thread index
// the pool does not promise. A chunk takes a free object (or a new one when none is free)
// and gives it back when done: as many objects exist as chunks ran at once, i.e. at most one
// per worker.
//
// Conventions
//  - What a scratch object holds must never reach a result: which object a chunk gets
//    depends on timing. (Stamps, queues, marks cleared or epoch-checked before use.)
//  - take() and give_back() are thread-safe; the pool owns the objects it holds and may
//    outlive a loop (kept across frames, so a frame allocates nothing once warm).
#pragma once

#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace glint {

template <class T>
class ScratchPool {
 public:
  // A free object, or make() (a callable returning std::unique_ptr<T>) when none is free.
  template <class Make>
  std::unique_ptr<T> take(Make&& make) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        std::unique_ptr<T> object = std::move(free_.back());
        free_.pop_back();
        return object;
      }
    }
    return std::forward<Make>(make)();
  }
  std::unique_ptr<T> take() {
    return take([] { return std::make_unique<T>(); });
  }

  void give_back(std::unique_ptr<T> object) {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(object));
  }

  // Objects held now (not those taken).
  size_t free_count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return free_.size();
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<T>> free_;
};

}  // namespace glint
