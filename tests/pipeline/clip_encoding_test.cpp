// A video or the stream on stdout as `articula render` writes it: the encoder with one worker
// thread hands each frame's colour image to an io::ClipWriter. Frames reach the writer in the order
// pushed, the render thread does not wait on a stuck pipe while the queue has room, a writer's
// error comes back on push(), and an abandoned video leaves no file.
#include "pipeline/encoder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

#include "io/frame_stream.hpp"
#include "io/video_writer.hpp"
#include "support/video.hpp"

namespace articula::pipeline {
namespace {

image::Image numbered(int width, int height, int f) {
  image::Image img(width, height);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = static_cast<std::uint8_t>(static_cast<std::size_t>(f) + i % 3);
  return img;
}

RenderedFrame rendered(int width, int height, int f) {
  RenderedFrame frame;
  frame.frame = f;
  frame.images.color = numbered(width, height, f);
  return frame;
}

// What render_command.cpp's renderClip sets up: one worker, the colour image to the writer.
Encoder clipEncoder(io::ClipWriter& writer, std::function<void(int)> onWritten = nullptr) {
  return Encoder(1, kEncoderQueue, [&writer](const RenderedFrame& f) { writer.write(f.images.color); },
                 std::move(onWritten));
}

// A pipe whose reading end is drained into `bytes` by a thread once start() is called.
class Drain {
 public:
  Drain() { EXPECT_EQ(::pipe(fds_), 0); }
  ~Drain() {
    start();
    if (thread_.joinable()) thread_.join();
    if (fds_[0] >= 0) ::close(fds_[0]);
  }
  int writeEnd() const { return fds_[1]; }
  void start() {
    if (thread_.joinable()) return;
    thread_ = std::thread([this] {
      std::uint8_t buffer[1 << 16];
      ssize_t n = 0;
      while ((n = ::read(fds_[0], buffer, sizeof buffer)) > 0) bytes.insert(bytes.end(), buffer, buffer + n);
    });
  }
  // Closes the writing end (the stream is over) and waits for the reader to see the end.
  void finish() {
    ::close(fds_[1]);
    start();
    thread_.join();
  }
  void closeReadEnd() {
    ::close(fds_[0]);
    fds_[0] = -1;
  }
  std::vector<std::uint8_t> bytes;

 private:
  int fds_[2] = {-1, -1};
  std::thread thread_;
};

TEST(ClipEncoding, FramesReachTheWriterInTheOrderPushed) {
  Drain pipe;
  pipe.start();
  std::vector<int> written;
  std::vector<std::uint8_t> expected;
  io::FrameStream stream(pipe.writeEnd(), "pipe", io::StreamFormat::Rgba);
  {
    Encoder encoder = clipEncoder(stream, [&](int f) { written.push_back(f); });
    for (int f = 0; f < 40; ++f) {
      RenderedFrame frame = rendered(16, 8, f);
      expected.insert(expected.end(), frame.images.color.rgba.begin(), frame.images.color.rgba.end());
      encoder.push(std::move(frame));
    }
    encoder.finish();
  }
  pipe.finish();
  EXPECT_EQ(pipe.bytes, expected);
  std::vector<int> all(40);
  for (int f = 0; f < 40; ++f) all[static_cast<std::size_t>(f)] = f;
  EXPECT_EQ(written, all);
}

TEST(ClipEncoding, TheRenderThreadDoesNotWaitOnAStuckPipeWhileTheQueueHasRoom) {
  Drain pipe;  // nobody reads until the pushes are done (or 20 s have passed: then this fails)
  std::atomic<bool> pushed{false};
  std::atomic<bool> readerStartedFirst{false};
  std::mutex m;
  std::condition_variable cv;
  std::thread watchdog([&] {
    std::unique_lock lock(m);
    if (!cv.wait_for(lock, std::chrono::seconds(20), [&] { return pushed.load(); })) readerStartedFirst = true;
    pipe.start();
  });
  io::FrameStream stream(pipe.writeEnd(), "pipe", io::StreamFormat::Rgba);
  {
    // 1 MB frames: the first fills the pipe and blocks the worker; three more wait in the queue.
    Encoder encoder = clipEncoder(stream);
    for (int f = 0; f < 4; ++f) encoder.push(rendered(512, 512, f));
    {
      std::lock_guard lock(m);
      pushed = true;
    }
    cv.notify_all();
    encoder.finish();
  }
  watchdog.join();
  pipe.finish();
  EXPECT_FALSE(readerStartedFirst) << "push() blocked although the queue had room";
  EXPECT_EQ(pipe.bytes.size(), 4u * 512 * 512 * 4);
}

TEST(ClipEncoding, AWritersErrorComesBackOnPush) {
  Drain pipe;
  pipe.closeReadEnd();  // the reader has gone: `articula render -o - | head -c 0`
  io::FrameStream stream(pipe.writeEnd(), "stdout", io::StreamFormat::Rgba);
  Encoder encoder = clipEncoder(stream);
  bool closed = false;
  try {
    for (int f = 0; f < 100; ++f) encoder.push(rendered(16, 8, f));
    encoder.finish();
  } catch (const io::OutputClosed&) {
    closed = true;
  }
  EXPECT_TRUE(closed);
  pipe.finish();
}

class ClipEncodingVideo : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(test::haveFfmpeg());
    dir_ = test::freshDir("stream_encoder_test", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    settings_.width = 64;
    settings_.height = 48;
    settings_.fps = 24;
    settings_.ffmpeg = io::findVideoEncoder(settings_.format, std::getenv("PATH"));
  }
  std::filesystem::path dir_;
  io::VideoSettings settings_;
};

TEST_F(ClipEncodingVideo, AFinishedVideoHasEveryFrame) {
  {
    io::VideoWriter video(dir_ / "clip.mp4", settings_);
    {
      Encoder encoder = clipEncoder(video);
      for (int f = 0; f < 24; ++f) encoder.push(rendered(64, 48, f * 8));
      encoder.finish();
    }
    video.finish();
  }
  const test::VideoProbe p = test::probeVideo(dir_ / "clip.mp4");
  EXPECT_EQ(p.frames, 24) << p.text;
  EXPECT_EQ(p.avgFrameRate, "24/1");
  EXPECT_EQ(test::listing(dir_), std::vector<std::string>{"clip.mp4"});
}

TEST_F(ClipEncodingVideo, AnAbandonedVideoLeavesNoFile) {
  {
    io::VideoWriter video(dir_ / "clip.mp4", settings_);
    Encoder encoder = clipEncoder(video);
    for (int f = 0; f < 10; ++f) encoder.push(rendered(64, 48, f * 8));
  }  // no finish(): a signal stopped the render
  EXPECT_EQ(test::listing(dir_), std::vector<std::string>{});
}

}  // namespace
}  // namespace articula::pipeline
