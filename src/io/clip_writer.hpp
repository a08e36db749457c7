#pragma once
// One output that takes a clip's frames in order: a video file (video_writer.hpp) or a stream of
// raw frames or PNGs on stdout (frame_stream.hpp). `articula render` feeds one from the
// encoder's one worker thread (pipeline::Encoder with a single thread keeps the frames' order).
#include <stdexcept>

#include "image/image.hpp"

namespace articula::io {

class ClipWriter {
 public:
  virtual ~ClipWriter() = default;  // without finish(): the output is abandoned (a video's partial file removed)
  // Appends one frame. Throws EnvironmentError when the output fails, OutputClosed when its
  // reader has gone.
  virtual void write(const image::Image& frame) = 0;
  // Ends the output after the last frame (a video is then complete under its final name). Throws
  // as write() does.
  virtual void finish() = 0;
};

// The reader of a stream closed it (EPIPE: `articula render -o - | head -c 100`): not a failure
// of articula's, the render just has nobody left to render for.
struct OutputClosed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace articula::io
