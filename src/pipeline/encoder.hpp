#pragma once
// PNG encoding on worker threads while the next frame renders. The queue is bounded, so memory
// stays flat however many frames a run has: push() blocks while `capacity` frames wait.
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "image/image.hpp"
#include "io/png.hpp"

namespace articula::pipeline {

// What `articula render` uses; docs/PERFORMANCE.md gives the measurements behind both numbers.
inline constexpr int kEncoderThreads = 2;
inline constexpr std::size_t kEncoderQueue = 3;

class Encoder {
 public:
  // onWritten(frame) runs on a worker thread after a frame's PNG is in place.
  Encoder(int threads, std::size_t capacity, io::PngOptions options, std::function<void(int)> onWritten);
  ~Encoder();  // finishes the queued frames
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;

  // Queues one frame. Rethrows the first error a worker met (e.g. a full disk), so the render
  // loop stops at once.
  void push(int frame, image::Image image, std::filesystem::path path);
  // Waits for every queued frame; rethrows the first error.
  void finish();
  // An image whose storage a written frame has given back (or an empty one): reusing it spares
  // the page faults of a fresh frame-sized allocation on every frame.
  image::Image takeSpare();

 private:
  struct Job {
    int frame;
    image::Image image;
    std::filesystem::path path;
  };
  void work();
  void rethrow();

  io::PngOptions options_;
  std::function<void(int)> onWritten_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::vector<image::Image> spares_;
  int busy_ = 0;
  bool closing_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace articula::pipeline
