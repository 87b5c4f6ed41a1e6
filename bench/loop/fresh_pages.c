// bench/loop/fresh_pages.c: what a fresh page of anonymous memory costs on this machine, for
// bench/loop's README ("The ceiling"). Maps 64 MiB on small pages three times and times, per 4 KiB
// page: the first write of each page (a page fault), MADV_POPULATE_WRITE of the whole mapping
// followed by the first write of each page, and a second write; the minor faults of each phase
// are counted by getrusage.
//
//   gcc -O2 bench/loop/fresh_pages.c -o /tmp/fresh_pages && /tmp/fresh_pages
#define _GNU_SOURCE
#include <stdio.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <time.h>

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23
#endif

static const size_t kBytes = (size_t)64 << 20, kPage = 4096;

static double nowUs(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e6 + t.tv_nsec / 1e3;
}

static long minorFaults(void) {
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

static char* freshMapping(void) {
  char* p = mmap(NULL, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) return NULL;
  madvise(p, kBytes, MADV_NOHUGEPAGE);
  return p;
}

// Writes one byte a page; the microseconds a page it took, and the faults it made.
static double touch(char* p, char value, long* faults) {
  long f = minorFaults();
  double t = nowUs();
  for (size_t i = 0; i < kBytes; i += kPage) p[i] = value;
  t = nowUs() - t;
  *faults = minorFaults() - f;
  return t / (kBytes / kPage);
}

int main(void) {
  for (int round = 1; round <= 3; ++round) {
    char* a = freshMapping();
    char* b = freshMapping();
    if (!a || !b) {
      perror("mmap");
      return 1;
    }
    long faults, populateFaults, afterFaults, againFaults;
    double first = touch(a, 1, &faults);
    long f = minorFaults();
    double t = nowUs();
    int populated = madvise(b, kBytes, MADV_POPULATE_WRITE) == 0;
    double populate = (nowUs() - t) / (kBytes / kPage);
    populateFaults = minorFaults() - f;
    double after = touch(b, 1, &afterFaults);
    double again = touch(b, 2, &againFaults);
    printf("round %d, per 4 KiB page: first write %.2f us (%ld faults); ", round, first, faults);
    if (populated)
      printf("MADV_POPULATE_WRITE %.2f us (%ld faults), then first write %.2f us (%ld faults); ", populate,
             populateFaults, after, afterFaults);
    else
      printf("MADV_POPULATE_WRITE refused by this kernel; ");
    printf("second write %.3f us (%ld faults)\n", again, againFaults);
    munmap(a, kBytes);
    munmap(b, kBytes);
  }
  return 0;
}
