// bench/loop/ceiling.c: the preload library of `bench/loop/run --ceiling` (see README.md, "The
// ceiling"). Loaded into deco-core (and ignored by every other program the run starts), it applies
// the two memory policies the rounds of README.md measured as the largest levers, whatever memory
// they cost: JavaScriptCore's allocator (libpas) never gives freed pages back (its scavenger is
// suspended), and every read-write private anonymous mapping of more than 64 MiB (JavaScriptCore's
// address-space reservations, which deco-core leaves on small pages) is advised MADV_HUGEPAGE.
// deco-core's own mmap passes every call to the next definition, which is this one.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

static int inDecoCore;

__attribute__((constructor)) static void start(void) {
  char exe[4096];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n < 0) return;
  exe[n] = 0;
  const char* base = strrchr(exe, '/');
  if (strcmp(base ? base + 1 : exe, "deco-core") != 0) return;
  inDecoCore = 1;
  void* jsc = dlopen("libjavascriptcoregtk-4.1.so.0", RTLD_NOW | RTLD_NOLOAD);
  void (*suspend)(void) = jsc ? (void (*)(void))dlsym(jsc, "pas_scavenger_suspend") : NULL;
  if (!suspend) {
    fprintf(stderr, "ceiling.so: JavaScriptCore's pas_scavenger_suspend not found\n");
    _exit(2);
  }
  suspend();
}

void* mmap(void* address, size_t length, int prot, int flags, int fd, off_t offset) {
  static void* (*next)(void*, size_t, int, int, int, off_t);
  if (!next) next = (void* (*)(void*, size_t, int, int, int, off_t))dlsym(RTLD_NEXT, "mmap");
  void* mapped = next(address, length, prot, flags, fd, offset);
  if (inDecoCore && mapped != MAP_FAILED && length > ((size_t)64 << 20) && prot == (PROT_READ | PROT_WRITE) &&
      (flags & MAP_ANONYMOUS) && (flags & MAP_PRIVATE) && !(flags & MAP_FIXED))
    madvise(mapped, length, MADV_HUGEPAGE);
  return mapped;
}
