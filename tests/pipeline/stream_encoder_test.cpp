// The stream encoder behind video and stdout outputs: frames reach the writer in order from its
// worker thread, the render thread does not wait on a stuck pipe while the queue has room, a
// writer's error comes back on push(), and an abandoned video leaves no file.
#include "pipeline/stream_encoder.hpp"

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

TEST(StreamEncoder, FramesReachTheWriterInTheOrderPushed) {
  Drain pipe;
  pipe.start();
  std::vector<int> written;
  std::vector<std::uint8_t> expected;
  {
    StreamEncoder encoder(std::make_unique<io::FrameStream>(pipe.writeEnd(), "pipe", io::StreamFormat::Rgba), 3,
                          [&](int f) { written.push_back(f); });
    for (int f = 0; f < 40; ++f) {
      image::Image img = numbered(16, 8, f);
      expected.insert(expected.end(), img.rgba.begin(), img.rgba.end());
      encoder.push(f, std::move(img));
    }
    encoder.finish();
  }
  pipe.finish();
  EXPECT_EQ(pipe.bytes, expected);
  std::vector<int> all(40);
  for (int f = 0; f < 40; ++f) all[static_cast<std::size_t>(f)] = f;
  EXPECT_EQ(written, all);
}

TEST(StreamEncoder, TheRenderThreadDoesNotWaitOnAStuckPipeWhileTheQueueHasRoom) {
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
  {
    // 1 MB frames: the first fills the pipe and blocks the worker; three more wait in the queue.
    StreamEncoder encoder(std::make_unique<io::FrameStream>(pipe.writeEnd(), "pipe", io::StreamFormat::Rgba), 3,
                          nullptr);
    for (int f = 0; f < 4; ++f) encoder.push(f, numbered(512, 512, f));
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

TEST(StreamEncoder, AWritersErrorComesBackOnPush) {
  Drain pipe;
  pipe.closeReadEnd();  // the reader has gone: `articula render -o - | head -c 0`
  StreamEncoder encoder(std::make_unique<io::FrameStream>(pipe.writeEnd(), "stdout", io::StreamFormat::Rgba), 3,
                        nullptr);
  bool closed = false;
  try {
    for (int f = 0; f < 100; ++f) encoder.push(f, numbered(16, 8, f));
    encoder.finish();
  } catch (const io::OutputClosed&) {
    closed = true;
  }
  EXPECT_TRUE(closed);
  pipe.finish();
}

class StreamEncoderVideo : public ::testing::Test {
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

TEST_F(StreamEncoderVideo, AFinishedVideoHasEveryFrame) {
  {
    StreamEncoder encoder(std::make_unique<io::VideoWriter>(dir_ / "clip.mp4", settings_), 3, nullptr);
    for (int f = 0; f < 24; ++f) encoder.push(f, numbered(64, 48, f * 8));
    encoder.finish();
  }
  const test::VideoProbe p = test::probeVideo(dir_ / "clip.mp4");
  EXPECT_EQ(p.frames, 24) << p.text;
  EXPECT_EQ(p.avgFrameRate, "24/1");
  EXPECT_EQ(test::listing(dir_), std::vector<std::string>{"clip.mp4"});
}

TEST_F(StreamEncoderVideo, AnAbandonedVideoLeavesNoFile) {
  {
    StreamEncoder encoder(std::make_unique<io::VideoWriter>(dir_ / "clip.mp4", settings_), 3, nullptr);
    for (int f = 0; f < 10; ++f) encoder.push(f, numbered(64, 48, f * 8));
  }  // no finish(): a signal stopped the render
  EXPECT_EQ(test::listing(dir_), std::vector<std::string>{});
}

}  // namespace
}  // namespace articula::pipeline
