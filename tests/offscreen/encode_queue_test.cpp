// The encode queue: bounded memory, every job runs, errors stop the sequence.

#include "encode_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>

namespace liondance {
namespace {

TEST(EncodeQueue, RunsEveryJobWithinTheBufferBound) {
  std::atomic<int> done{0};
  std::mutex m;
  std::set<FramePixels*> seen;
  {
    EncodeQueue queue(2, 3);
    for (int i = 0; i < 40; ++i) {
      FramePixels* frame = queue.acquire();
      frame->width = i;
      queue.submit(frame, [&, i](const FramePixels& f) {
        EXPECT_EQ(f.width, i);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        std::lock_guard<std::mutex> lock(m);
        seen.insert(const_cast<FramePixels*>(&f));
        ++done;
      });
    }
    queue.finish();
    EXPECT_LE(queue.peakInUse(), 3);
  }
  EXPECT_EQ(done.load(), 40);
  EXPECT_LE(seen.size(), 3u);  // buffers are reused, not allocated per frame
}

TEST(EncodeQueue, FirstErrorStopsTheSequence) {
  EncodeQueue queue(1, 2);
  FramePixels* frame = queue.acquire();
  queue.submit(frame, [](const FramePixels&) { throw std::runtime_error("disk full"); });
  try {
    for (int i = 0; i < 100; ++i) {
      FramePixels* f = queue.acquire();
      queue.submit(f, [](const FramePixels&) {});
    }
    queue.finish();
    FAIL() << "the error was lost";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk full");
  }
}

TEST(EncodeQueue, AStopDropsTheJobsNotBegunAndFinishesTheOneRunning) {
  std::atomic<bool> stop{false};
  std::atomic<int> started{0}, finished{0};
  std::atomic<bool> release{false};
  EncodeQueue queue(1, 4, [&] { return stop.load(); });
  for (int i = 0; i < 4; ++i) {
    FramePixels* frame = queue.acquire();
    queue.submit(frame, [&](const FramePixels&) {
      ++started;
      while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      ++finished;
    });
  }
  while (started.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  stop = true;  // one job running, three queued
  release = true;
  queue.finish();
  EXPECT_EQ(started.load(), 1);
  EXPECT_EQ(finished.load(), 1) << "the job in hand was cut short";
  EXPECT_EQ(queue.dropped(), 3);
  // The buffers came back: acquiring does not block.
  for (int i = 0; i < 4; ++i) EXPECT_NE(queue.acquire(), nullptr);
}

}  // namespace
}  // namespace liondance
