// The encoder behind `articula render`: frames written whole and in place, a worker's error
// rethrown on the render thread, storage recycled, and the workers below the caller's priority.
#include "pipeline/encoder.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <string>

#include "common/error.hpp"
#include "io/png.hpp"

namespace articula::pipeline {
namespace {

namespace fs = std::filesystem;

class EncoderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("articula-encoder-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A small image that differs from frame to frame, so that a mixed-up frame shows.
  static image::Image frameImage(int f) {
    image::Image im(16, 8);
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        std::uint8_t* p = im.pixel(x, y);
        p[0] = static_cast<std::uint8_t>(f * 17 + x);
        p[1] = static_cast<std::uint8_t>(y * 9);
        p[2] = static_cast<std::uint8_t>(f);
        p[3] = 255;
      }
    return im;
  }
  fs::path path(int f) const { return dir_ / ("frame_" + std::to_string(f) + ".png"); }

  // A frame to queue, its colour frameImage(f).
  static RenderedFrame frame(int f) {
    RenderedFrame r;
    r.frame = f;
    r.images.color = frameImage(f);
    return r;
  }
  // Writes a frame's colour to path(f), as the frame writer writes colour frames.
  WriteFrame writeColour() const {
    return [this](const RenderedFrame& r) { io::writePng(r.images.color, path(r.frame)); };
  }

  fs::path dir_;
};

TEST_F(EncoderTest, WritesEveryQueuedFrameAsItsOwnPngAndCallsBackOncePerFrame) {
  std::mutex mutex;
  std::multiset<int> written;
  {
    Encoder encoder(kEncoderThreads, kEncoderQueue, writeColour(), [&](int f) {
      std::lock_guard lock(mutex);
      written.insert(f);
    });
    for (int f = 0; f < 12; ++f) encoder.push(frame(f));
    encoder.finish();
  }
  std::multiset<int> expected;
  for (int f = 0; f < 12; ++f) {
    expected.insert(f);
    image::Image back = io::readPng(path(f));
    image::Image want = frameImage(f);
    EXPECT_EQ(back, want) << "frame " << f;
  }
  EXPECT_EQ(written, expected);
  // Only the frames: no temporary left beside them.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 12);
}

TEST_F(EncoderTest, AWorkersErrorIsRethrownOnTheRenderThreadAndNothingMoreIsWritten) {
  std::ofstream(dir_ / "not-a-folder") << "x";  // the writer cannot create the frame's folder
  Encoder encoder(1, 1, [this](const RenderedFrame& r) {
    io::writePng(r.images.color, r.frame == 0 ? dir_ / "not-a-folder" / "frame_0.png" : path(r.frame));
  }, nullptr);
  encoder.push(frame(0));
  bool threw = false;
  try {
    for (int f = 1; f < 50; ++f) encoder.push(frame(f));
    encoder.finish();
  } catch (const EnvironmentError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("not-a-folder"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(threw);
  // The frames queued behind the failure are dropped, not written: at most the ones a worker had
  // taken before the error was seen (besides the file in the folder's place).
  EXPECT_LE(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1 + 2);
}

TEST_F(EncoderTest, AWrittenFramesStorageComesBackAsASpare) {
  Encoder encoder(1, 2, writeColour(), nullptr);
  EXPECT_TRUE(encoder.takeSpare().images.color.rgba.empty()) << "nothing written yet";
  encoder.push(frame(0));
  encoder.finish();
  const RenderedFrame spare = encoder.takeSpare();
  EXPECT_EQ(spare.images.color.rgba.size(), frameImage(0).rgba.size());
}

TEST_F(EncoderTest, WorkersRunTenNiceLevelsBelowTheCaller) {
  const int caller = ::getpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)));
  std::atomic<int> worker{-100};
  {
    Encoder encoder(1, 1, writeColour(), [&](int) {
      worker = ::getpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)));
    });
    encoder.push(frame(0));
    encoder.finish();
  }
  EXPECT_EQ(worker.load(), std::min(caller + 10, 19));
}

// Under an address-space cap a thread cannot get its stack: the constructor used to leave the
// threads it had started joinable, and unwinding called std::terminate (#19 item 7). In a child
// process with a real RLIMIT_AS, an encoder of more threads than the cap holds stacks for throws
// the environment's error after joining the others.
TEST(EncoderUnderLimits, AThreadThatCannotStartIsAnEnvironmentErrorNotTerminate) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "AddressSanitizer's allocator does not survive an address-space cap";
#endif
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlimit cap{256u << 20, 256u << 20};  // 8 MiB stacks: a few dozen threads at most
    if (::setrlimit(RLIMIT_AS, &cap) != 0) ::_exit(10);
    try {
      Encoder encoder(1000, 3, [](const RenderedFrame&) {}, nullptr);
      ::_exit(11);  // every thread started: the cap did not hold
    } catch (const EnvironmentError& e) {
      ::_exit(std::string(e.what()) == "encoder: cannot start a thread: Resource temporarily unavailable" ? 0 : 12);
    } catch (...) {
      ::_exit(13);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << " (6: std::terminate)";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10: no cap, 11: no failure, 12: another message, 13: another exception";
}

}  // namespace
}  // namespace articula::pipeline
