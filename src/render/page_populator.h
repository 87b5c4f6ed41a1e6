// PagePopulator: a thread that makes a range of a large array's pages resident (madvise
// MADV_POPULATE_WRITE, Linux 5.14 and later) while the thread that asked goes on with other
// work, so that the kernel zeroes the fresh pages a recorded frame is about to grow into on
// another core, ahead of the writer, instead of in the writer's page faults. It populates only
// what it is asked for. Where the kernel does not know the advice, it does nothing and the
// writer faults the pages in itself.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

namespace deco {

class PagePopulator {
 public:
  // Null where the kernel has been found not to populate pages on advice, or no thread can be
  // started.
  static std::unique_ptr<PagePopulator> start();
  ~PagePopulator();  // waits for the populating under way, then the thread ends
  PagePopulator(const PagePopulator&) = delete;
  PagePopulator& operator=(const PagePopulator&) = delete;

  // Populates [from, to) (page-aligned, in a writable mapping) from now on, instead of what it
  // was asked for before. Does not wait.
  void populate(void* from, void* to);
  // Populates nothing more; returns once no populating is under way (before the mapping is
  // moved, grown or unmapped).
  void stop();

 private:
  PagePopulator();
  void run();

  std::mutex mutex_;
  std::condition_variable wake_;  // a request, the end, or the populating under way ended
  char* next_ = nullptr;          // [next_, end_): what is still to populate
  char* end_ = nullptr;
  bool busy_ = false;             // the thread is in madvise, on the mapping of the request
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace deco
