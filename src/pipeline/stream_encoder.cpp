#include "pipeline/stream_encoder.hpp"

namespace articula::pipeline {

StreamEncoder::StreamEncoder(std::unique_ptr<io::ClipWriter> writer, std::size_t capacity,
                             std::function<void(int)> onWritten)
    : writer_(std::move(writer)), onWritten_(std::move(onWritten)), capacity_(capacity) {
  worker_ = std::thread([this] { work(); });
}

StreamEncoder::~StreamEncoder() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  worker_.join();
  writer_.reset();  // after the worker: abandoning a video kills ffmpeg and removes its file
}

void StreamEncoder::push(int frame, image::Image image) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back({frame, std::move(image)});
  lock.unlock();
  changed_.notify_all();
}

void StreamEncoder::finish() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return (queue_.empty() && !writing_) || error_; });
    if (error_) std::rethrow_exception(error_);
  }
  writer_->finish();  // the worker is idle and stays so: nothing more is pushed
}

image::Image StreamEncoder::takeSpare() {
  std::lock_guard lock(mutex_);
  if (spares_.empty()) return {};
  image::Image spare = std::move(spares_.back());
  spares_.pop_back();
  return spare;
}

void StreamEncoder::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (closing_) return;
    Job job = std::move(queue_.front());
    queue_.pop_front();
    writing_ = true;
    lock.unlock();
    changed_.notify_all();
    std::exception_ptr failure;
    try {
      writer_->write(job.image);
      if (onWritten_) onWritten_(job.frame);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    writing_ = false;
    if (spares_.size() < capacity_ + 1) spares_.push_back(std::move(job.image));
    if (failure) {
      error_ = failure;  // the first and the last: nothing more is written after it
      queue_.clear();
      changed_.notify_all();
      changed_.wait(lock, [&] { return closing_; });
      return;
    }
    changed_.notify_all();
  }
}

}  // namespace articula::pipeline
