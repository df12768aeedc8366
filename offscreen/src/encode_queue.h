#pragma once
// Encoding is the slow step (a 1280x720 PNG costs more than drawing it), so
// frames are encoded on worker threads while the next one draws. The queue
// owns a fixed pool of frame buffers: the renderer blocks when all of them
// wait to be encoded, so memory stays flat over any sequence length.

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "frame_renderer.h"

namespace liondance {

class EncodeQueue {
 public:
  using Job = std::function<void(const FramePixels&)>;

  /// `workers` >= 1 threads; `buffers` >= 1 frames in flight (drawn, queued
  /// or being encoded). When `stop` is given and returns true (a stop signal),
  /// a worker drops each queued job instead of starting it (a job already
  /// running finishes): the frames in hand are finished or dropped, never cut.
  EncodeQueue(int workers, int buffers, std::function<bool()> stop = {});
  /// Waits for the workers; pending jobs are dropped after an error.
  ~EncodeQueue();
  EncodeQueue(const EncodeQueue&) = delete;
  EncodeQueue& operator=(const EncodeQueue&) = delete;

  /// A free buffer to render into; blocks while none is free. Rethrows the
  /// first error a job threw, so a failing sequence stops early.
  FramePixels* acquire();
  /// Queues `job` on `frame` (from acquire); the buffer is free again after.
  void submit(FramePixels* frame, Job job);
  /// Waits until every submitted job has run; rethrows the first error.
  void finish();

  /// Most buffers ever in use at once (for tests of the bound).
  int peakInUse() const;
  /// Jobs dropped because `stop` said so.
  int dropped() const;

 private:
  void work();
  void rethrowLocked();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::unique_ptr<FramePixels>> storage_;
  std::vector<FramePixels*> free_;
  std::deque<std::pair<FramePixels*, Job>> jobs_;
  int running_ = 0;
  int peak_in_use_ = 0;
  int dropped_ = 0;
  std::function<bool()> stop_;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

}  // namespace liondance
