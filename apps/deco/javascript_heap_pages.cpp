// JavaScriptCore's heap on 2 MiB pages: a memory policy of the program, as the launcher's
// glibc.malloc.hugetlb=1 is malloc's. JavaScriptCore maps its memory with mmap itself, and the
// kernel gives that memory 4 KiB at a time: at 2M modules (Listing 1's tree) 97,000 page faults,
// ~9 µs each on a virtual machine. deco-core defines mmap, so that the dynamic linker binds every
// library's calls to this one (the executable comes first in its lookup order; test binaries
// and libraries do not link this file). Each call is passed on to the next definition (glibc's,
// or a sanitizer's), and a mapping JavaScriptCore's code asked for that is read-write, private,
// anonymous and of 2-64 MiB is advised MADV_HUGEPAGE: the 32 MiB chunks its allocator (libpas)
// carves the garbage-collected cells from, and its large objects. Left on small pages: its JIT's
// code region (executable), its address-space reservations above 64 MiB (128 MiB, 8 GiB and
// 128 GiB, of which a start-up touches a few pages each: huge pages there cost 9 MB more resident
// memory at start-up), thread stacks (glibc maps them itself), and every mapping of another
// library or of deco's own code (which advises its own). The cost is the parts of 2 MiB pages
// the heap has not filled yet: 4 MB at start-up, ~3 B a module at 2M modules. DECO_JS_HUGE_PAGES=0
// turns it off. Figures: bench/README.md "JavaScriptCore's heap on 2 MiB pages".
#include <dlfcn.h>
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>

namespace {

using Mmap = void* (*)(void*, size_t, int, int, int, off_t);

constexpr size_t kSmallestHeapMapping = size_t(2) << 20, kLargestHeapMapping = size_t(64) << 20;

bool looksLikeHeap(size_t length, int prot, int flags) {
  return prot == (PROT_READ | PROT_WRITE) && (flags & MAP_ANONYMOUS) && (flags & MAP_PRIVATE) &&
         !(flags & (MAP_FIXED | MAP_STACK)) && length >= kSmallestHeapMapping && length <= kLargestHeapMapping;
}

// Where JavaScriptCore is loaded (the base of the shared object its C API lies in), or nullptr:
// policy off (DECO_JS_HUGE_PAGES=0) or no JavaScriptCore.
const void* javascriptCore() {
  const char* setting = std::getenv("DECO_JS_HUGE_PAGES");
  if (setting && std::strcmp(setting, "0") == 0) return nullptr;
  Dl_info info;
  void* api = dlsym(RTLD_DEFAULT, "JSGlobalContextCreate");
  return api && dladdr(api, &info) ? info.dli_fbase : nullptr;
}

bool fromJavaScriptCore(const void* caller) {
  static const void* const library = javascriptCore();
  Dl_info info;
  return library && dladdr(caller, &info) && info.dli_fbase == library;
}

}  // namespace

extern "C" void* mmap(void* address, size_t length, int prot, int flags, int fd, off_t offset) noexcept {
  static const auto next = reinterpret_cast<Mmap>(dlsym(RTLD_NEXT, "mmap"));
  void* mapped = next(address, length, prot, flags, fd, offset);
  if (mapped != MAP_FAILED && looksLikeHeap(length, prot, flags) && fromJavaScriptCore(__builtin_return_address(0)))
    madvise(mapped, length, MADV_HUGEPAGE);  // a kernel without huge pages refuses: small pages
  return mapped;
}
