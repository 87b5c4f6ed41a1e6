// BandPipeline: an image's rows made band by band on a second thread while the caller reads the
// bands made before, in order — so that making the rows (a pattern fill's drawing,
// render/pattern_bands.h) and using them (PNG encoding) run on two cores at once, with a few
// bands of memory instead of the whole image. Band b is rows b × bandRows … of a width × height
// image (the last one shorter when bandRows does not divide the height); the drawing thread makes
// it with draw(top, count, pixels) into count × width transparent pixels (row-major, no padding).
// Deterministic: a band's pixels are whatever draw makes of them, whichever thread runs when.
//
// Race-free by construction: a buffer is handed from one thread to the other only through the
// counts of bands drawn and bands released, both under one mutex — the drawing thread writes a
// buffer only after the reader released the band that used it before, and the reader reads a band
// only after the drawing thread counted it drawn (each mutex hand-over orders the pixels' writes
// before their reads). `draw` runs on the drawing thread only, one band after another.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "image/image.h"

namespace deco {

class BandPipeline {
 public:
  using Draw = std::function<void(int top, int count, Rgba* pixels)>;

  // Starts drawing band 0. `draw` must outlive the pipeline. Throws std::invalid_argument for a
  // size out of Image's limits or bandRows < 1.
  BandPipeline(int width, int height, int bandRows, Draw draw);
  // Stops the drawing thread (after the band it is drawing) and waits for it.
  ~BandPipeline();
  BandPipeline(const BandPipeline&) = delete;
  BandPipeline& operator=(const BandPipeline&) = delete;

  // Row y's width pixels, valid until a row of a later band is asked for; waits until its band
  // is drawn. Rows are asked for in ascending order. Rethrows what `draw` threw.
  const Rgba* row(int y);

 private:
  // Bands drawn ahead of the one being read, at most.
  static constexpr int kBuffers = 3;

  void drawBands();  // the drawing thread

  int width_, height_, bandRows_, bandCount_;
  Draw draw_;
  std::vector<std::vector<Rgba>> buffers_;  // band b is drawn into buffers_[b % kBuffers]
  std::mutex mutex_;
  std::condition_variable changed_;
  int drawn_ = 0;     // bands drawn so far (under mutex_)
  int released_ = 0;  // bands the reader is done with (under mutex_)
  bool stop_ = false;  // under mutex_
  std::exception_ptr failure_;  // what draw threw (under mutex_)
  int reading_ = -1;  // the band row() read last (the reader's own)
  std::thread thread_;
};

}  // namespace deco
