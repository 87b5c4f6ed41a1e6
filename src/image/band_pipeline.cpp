#include "image/band_pipeline.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace deco {

BandPipeline::BandPipeline(int width, int height, int bandRows, Draw draw)
    : width_(width), height_(height), bandRows_(bandRows), draw_(std::move(draw)) {
  Image::checkSize(width, height, "band pipeline image");
  if (bandRows < 1) throw std::invalid_argument("band pipeline: " + std::to_string(bandRows) + " rows a band (at least 1)");
  bandCount_ = (height + bandRows - 1) / bandRows;
  size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(std::min(bandRows, height));
  for (int i = 0; i < std::min(kBuffers, bandCount_); ++i) buffers_.emplace_back(pixels);
  thread_ = std::thread(&BandPipeline::drawBands, this);
}

BandPipeline::~BandPipeline() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void BandPipeline::drawBands() {
  for (int band = 0; band < bandCount_; ++band) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || band - released_ < kBuffers; });
      if (stop_) return;
    }
    std::vector<Rgba>& buffer = buffers_[static_cast<size_t>(band % kBuffers)];
    int top = band * bandRows_, count = std::min(bandRows_, height_ - top);
    std::fill(buffer.begin(), buffer.end(), Rgba{});
    try {
      draw_(top, count, buffer.data());
    } catch (...) {
      std::lock_guard lock(mutex_);
      failure_ = std::current_exception();
      changed_.notify_all();
      return;
    }
    {
      std::lock_guard lock(mutex_);
      drawn_ = band + 1;
    }
    changed_.notify_all();
  }
}

const Rgba* BandPipeline::row(int y) {
  int band = y / bandRows_;
  if (band != reading_) {
    {
      std::unique_lock lock(mutex_);
      released_ = band;  // every band before this one has been read
      changed_.notify_all();
      changed_.wait(lock, [&] { return drawn_ > band || failure_; });
      if (drawn_ <= band) std::rethrow_exception(failure_);
    }
    reading_ = band;
  }
  return buffers_[static_cast<size_t>(band % kBuffers)].data() + static_cast<size_t>(y - band * bandRows_) * static_cast<size_t>(width_);
}

}  // namespace deco
