#pragma once
// Frames handed, in order, to one io::ClipWriter (a video's ffmpeg, the stream on stdout) by a
// worker thread while the next frame renders. The queue is bounded, as the PNG encoder's is: push()
// blocks only while `capacity` frames wait, so the render thread never waits on ffmpeg's pipe
// while the queue has room, and memory stays flat however long the clip.
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "image/image.hpp"
#include "io/clip_writer.hpp"

namespace articula::pipeline {

class StreamEncoder {
 public:
  // onWritten(frame) runs on the worker thread after the writer has taken the frame.
  StreamEncoder(std::unique_ptr<io::ClipWriter> writer, std::size_t capacity,
                std::function<void(int)> onWritten);
  // Without finish() (an error or a signal stopped the render): the queued frames are dropped and
  // the writer is abandoned (a video's partial file is removed).
  ~StreamEncoder();
  StreamEncoder(const StreamEncoder&) = delete;
  StreamEncoder& operator=(const StreamEncoder&) = delete;

  // Queues the next frame (frames reach the writer in the order pushed). Rethrows the first error
  // the writer met (EnvironmentError, io::OutputClosed), so the render loop stops at once.
  void push(int frame, image::Image image);
  // Waits for every queued frame, then ends the writer (the video is then in place); rethrows.
  void finish();
  // An image whose storage a written frame has given back (or an empty one), as Encoder's.
  image::Image takeSpare();

 private:
  struct Job {
    int frame;
    image::Image image;
  };
  void work();

  std::unique_ptr<io::ClipWriter> writer_;
  std::function<void(int)> onWritten_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::vector<image::Image> spares_;
  bool writing_ = false;  // the worker holds a frame
  bool closing_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace articula::pipeline
