#include "pipeline/encoder.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <system_error>

#include "common/error.hpp"

namespace articula::pipeline {

Encoder::Encoder(int threads, std::size_t capacity, WriteFrame write, std::function<void(int)> onWritten)
    : write_(std::move(write)), onWritten_(std::move(onWritten)), capacity_(capacity) {
  workers_.reserve(static_cast<std::size_t>(std::max(threads, 0)));
  try {
    for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
  } catch (const std::system_error& e) {
    // A thread that cannot start (no memory for its stack under ulimit -v, a limit on threads)
    // is the environment's failure; the threads already started are joined first, since the
    // destructor does not run for a constructor that throws and a joinable std::thread's
    // destructor calls std::terminate.
    stop();
    throw EnvironmentError(std::string("encoder: cannot start a thread: ") + e.code().message());
  }
}

Encoder::~Encoder() {
  stop();
}

void Encoder::stop() noexcept {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_)
    if (t.joinable()) t.join();
}

void Encoder::rethrow() {
  if (error_) std::rethrow_exception(error_);
}

void Encoder::push(RenderedFrame frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
  rethrow();
  queue_.push_back(std::move(frame));
  lock.unlock();
  changed_.notify_all();
}

void Encoder::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && busy_ == 0) || error_; });
  rethrow();
}

RenderedFrame Encoder::takeSpare() {
  std::lock_guard lock(mutex_);
  if (spares_.empty()) return {};
  RenderedFrame spare = std::move(spares_.back());
  spares_.pop_back();
  return spare;
}

namespace {

// Encoding is background work: at a lower priority than the render thread and llvmpipe's
// rasteriser threads, it fills the moments they leave a core idle instead of taking cores from
// them. The gain measured on 2 cores is small (end to end 89-94% of render only at nice 0,
// 93-96% at nice 10, one run each, within the spread of repeated pairs), and with two competing
// busy loops the encoder still kept up (docs/PERFORMANCE.md): an encode is a tenth of a frame's
// render. Linux applies a nice value to one thread when given its thread id. A failure (a
// sandbox that forbids it) only costs that gain, so it is ignored.
void lowerThisThreadsPriority() {
#ifdef __linux__
  const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
  errno = 0;
  const int nice = ::getpriority(PRIO_PROCESS, tid);
  if (errno == 0) (void)::setpriority(PRIO_PROCESS, tid, std::min(nice + 10, 19));
#endif
}

}  // namespace

void Encoder::work() {
  lowerThisThreadsPriority();
  for (;;) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty()) return;
    if (error_) {  // after a failure, drop the rest: nothing more is written
      queue_.clear();
      changed_.notify_all();
      continue;
    }
    RenderedFrame job = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    lock.unlock();
    changed_.notify_all();
    std::exception_ptr failure;
    try {
      write_(job);
      if (onWritten_) onWritten_(job.frame);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (spares_.size() < capacity_ + workers_.size()) spares_.push_back(std::move(job));
    --busy_;
    if (failure && !error_) error_ = failure;
    lock.unlock();
    changed_.notify_all();
  }
}

}  // namespace articula::pipeline
