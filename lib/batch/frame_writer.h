// polyview batch: encodes and writes frames on a second thread while the next one renders. The
// queue holds at most `capacity` frames, so memory stays bounded however long the sequence.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace pv {

class FrameWriter {
 public:
  explicit FrameWriter(size_t capacity = 2);
  ~FrameWriter();  // finishes what is queued
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues a write; blocks while the queue is full. Rethrows the first failed write's error,
  // after which nothing more is written.
  void submit(std::function<void()> write);
  // Waits until every queued write is done; rethrows the first failure.
  void finish();

 private:
  void run();
  size_t capacity_;
  std::deque<std::function<void()>> queue_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr failure_;
  std::thread thread_;
};

}  // namespace pv
