#include "render/page_populator.h"

#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <system_error>

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23
#endif

namespace deco {

namespace {

constexpr size_t kChunk = size_t{2} << 20;  // populated per madvise: one huge page
std::atomic<bool> unsupported{false};      // the kernel refused the advice once

}  // namespace

std::unique_ptr<PagePopulator> PagePopulator::start() {
  if (unsupported.load(std::memory_order_relaxed)) return nullptr;
  try {
    return std::unique_ptr<PagePopulator>(new PagePopulator());
  } catch (const std::system_error&) {  // no thread to be had (a limit on threads): the writer faults them in
    return nullptr;
  }
}

PagePopulator::PagePopulator() : thread_([this] { run(); }) {}

PagePopulator::~PagePopulator() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void PagePopulator::populate(void* from, void* to) {
  {
    std::lock_guard lock(mutex_);
    next_ = static_cast<char*>(from);
    end_ = static_cast<char*>(to);
  }
  wake_.notify_all();
}

void PagePopulator::stop() {
  std::unique_lock lock(mutex_);
  next_ = end_ = nullptr;
  wake_.wait(lock, [this] { return !busy_; });
}

void PagePopulator::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return quit_ || next_ < end_; });
    if (quit_) return;
    char* from = next_;
    char* to = std::min(end_, from + kChunk);
    next_ = to;
    busy_ = true;
    lock.unlock();
    int failed = madvise(from, static_cast<size_t>(to - from), MADV_POPULATE_WRITE) != 0 ? errno : 0;
    lock.lock();
    busy_ = false;
    if (failed == EINVAL) unsupported.store(true, std::memory_order_relaxed);
    if (failed && failed != EINTR && failed != EAGAIN) next_ = end_ = nullptr;  // the writer faults them in
    wake_.notify_all();
  }
}

}  // namespace deco
