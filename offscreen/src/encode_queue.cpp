#include "encode_queue.h"

#include <algorithm>
#include <utility>

namespace liondance {

EncodeQueue::EncodeQueue(int workers, int buffers, std::function<bool()> stop) : stop_(std::move(stop)) {
  for (int i = 0; i < std::max(1, buffers); ++i) {
    storage_.push_back(std::make_unique<FramePixels>());
    free_.push_back(storage_.back().get());
  }
  for (int i = 0; i < std::max(1, workers); ++i) threads_.emplace_back([this] { work(); });
}

EncodeQueue::~EncodeQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    if (error_) jobs_.clear();
  }
  changed_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void EncodeQueue::rethrowLocked() {
  if (error_) std::rethrow_exception(error_);
}

FramePixels* EncodeQueue::acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !free_.empty() || error_; });
  rethrowLocked();
  FramePixels* frame = free_.back();
  free_.pop_back();
  peak_in_use_ = std::max(peak_in_use_, static_cast<int>(storage_.size() - free_.size()));
  return frame;
}

void EncodeQueue::submit(FramePixels* frame, Job job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.emplace_back(frame, std::move(job));
  }
  changed_.notify_all();
}

void EncodeQueue::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (jobs_.empty() && running_ == 0) || error_; });
  rethrowLocked();
}

int EncodeQueue::peakInUse() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return peak_in_use_;
}

int EncodeQueue::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

void EncodeQueue::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !jobs_.empty() || stopping_; });
    if (jobs_.empty()) return;
    auto [frame, job] = std::move(jobs_.front());
    jobs_.pop_front();
    ++running_;
    lock.unlock();
    std::exception_ptr failure;
    bool dropped = false;
    try {
      // Told to stop: a frame not begun is dropped (a later run draws it).
      if (stop_ && stop_())
        dropped = true;
      else
        job(*frame);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (dropped) ++dropped_;
    --running_;
    if (failure && !error_) error_ = failure;
    if (error_) jobs_.clear();  // stop early: the sequence failed
    free_.push_back(frame);
    changed_.notify_all();
  }
}

}  // namespace liondance
