#include "glint/core/parallel.h"

#include <algorithm>

namespace glint {

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  size_ = threads;
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::run(int64_t chunks, const std::function<void(int64_t)>& task) {
  if (chunks <= 0) return;
  if (workers_.empty() || chunks == 1) {
    for (int64_t c = 0; c < chunks; ++c) task(c);
    return;
  }
  std::unique_lock lock(mutex_);
  task_ = &task;
  chunks_ = chunks;
  next_ = 0;
  finished_ = 0;
  error_chunk_ = -1;
  error_ = nullptr;
  ++generation_;
  wake_.notify_all();
  // The caller works too.
  while (next_ < chunks_) {
    const int64_t c = next_++;
    lock.unlock();
    std::exception_ptr e;
    try {
      task(c);
    } catch (...) {
      e = std::current_exception();
    }
    lock.lock();
    if (e && (error_chunk_ < 0 || c < error_chunk_)) error_chunk_ = c, error_ = e;
    ++finished_;
  }
  done_.wait(lock, [&] { return finished_ == chunks_; });
  task_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

void ThreadPool::worker_loop() {
  uint64_t seen = 0;
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || (generation_ != seen && task_ && next_ < chunks_); });
    if (stop_) return;
    seen = generation_;
    while (task_ && next_ < chunks_) {
      const int64_t c = next_++;
      const auto* task = task_;
      lock.unlock();
      std::exception_ptr e;
      try {
        (*task)(c);
      } catch (...) {
        e = std::current_exception();
      }
      lock.lock();
      if (e && (error_chunk_ < 0 || c < error_chunk_)) error_chunk_ = c, error_ = e;
      if (++finished_ == chunks_) done_.notify_all();
    }
  }
}

}  // namespace glint
