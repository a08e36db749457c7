#pragma once
// Encoding and writing on worker threads while the next frame renders. The queue is bounded, so
// memory stays flat however many frames a run has: push() blocks while `capacity` frames wait.
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "pipeline/rendered_frame.hpp"

namespace articula::pipeline {

// What `articula render` uses; docs/PERFORMANCE.md gives the measurements behind both numbers.
inline constexpr int kEncoderThreads = 2;
inline constexpr std::size_t kEncoderQueue = 3;

// Writes every file of one frame (FrameWriter::write); called on several worker threads at once.
using WriteFrame = std::function<void(const RenderedFrame&)>;

class Encoder {
 public:
  // write(frame) encodes and writes a frame's files; onWritten(frame number) runs on the same
  // worker thread after it returns. Throws EnvironmentError("encoder: cannot start a thread:
  // <reason>") when a worker thread cannot be started, after joining those that did.
  Encoder(int threads, std::size_t capacity, WriteFrame write, std::function<void(int)> onWritten);
  ~Encoder();  // finishes the queued frames
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;

  // Queues one frame. Rethrows the first error a worker met (e.g. a full disk), so the render
  // loop stops at once.
  void push(RenderedFrame frame);
  // Waits for every queued frame; rethrows the first error.
  void finish();
  // A frame whose storage a written frame has given back (or an empty one): reusing it spares
  // the page faults of fresh frame-sized allocations on every frame.
  RenderedFrame takeSpare();

 private:
  void work();
  void rethrow();
  void stop() noexcept;  // lets the workers finish the queue, and joins them

  WriteFrame write_;
  std::function<void(int)> onWritten_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<RenderedFrame> queue_;
  std::vector<RenderedFrame> spares_;
  int busy_ = 0;
  bool closing_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace articula::pipeline
