// The `deco` command: starts deco-core, the program itself (apps/deco/main.cpp), which lies in
// the same folder, with glibc's malloc asking for 2 MiB pages (GLIBC_TUNABLES
// glibc.malloc.hugetlb=1: madvise(MADV_HUGEPAGE) on the memory its arenas take). glibc reads
// tunables only as a process starts, so the program cannot set them for itself. A big scene
// touches hundreds of megabytes once: with 4 KiB pages the kernel's page faults were a third
// of the time of a million-triangle run; with 2 MiB pages the shaded PNG of bench/shaded took
// 1.1-1.4 s instead of 2.0 s. A tunable the user set already is kept, and so is theirs for
// this one. Uses only the C library, so that starting costs well under a millisecond.
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace {

constexpr char kCore[] = "deco-core";
constexpr char kHugePages[] = "glibc.malloc.hugetlb=1";

// deco-core beside this program, every link of /proc/self/exe resolved (build/deco may be a
// symbolic link to it); without /proc, "deco-core" alone (execvp then looks on PATH).
const char* corePath(char (&path)[PATH_MAX]) {
  ssize_t n = readlink("/proc/self/exe", path, sizeof path - sizeof kCore);
  if (n <= 0 || n >= static_cast<ssize_t>(sizeof path - sizeof kCore)) return kCore;
  path[n] = 0;
  std::strcpy(std::strrchr(path, '/') + 1, kCore);
  return path;
}

}  // namespace

int main(int, char** argv) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (!tunables || !*tunables) {
    setenv("GLIBC_TUNABLES", kHugePages, 1);
  } else if (!std::strstr(tunables, "glibc.malloc.hugetlb")) {
    size_t size = std::strlen(tunables) + sizeof kHugePages + 1;
    char* joined = static_cast<char*>(std::malloc(size));
    if (joined) {
      std::snprintf(joined, size, "%s:%s", tunables, kHugePages);
      setenv("GLIBC_TUNABLES", joined, 1);
    }
  }
  char buffer[PATH_MAX];
  const char* core = corePath(buffer);
  execvp(core, argv);
  std::fprintf(stderr, "deco: cannot start %s: %s\n", core, std::strerror(errno));
  return 2;
}
