#include "optim/heap_retention.hpp"

#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace girdle {

void retainHeapForSolves() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_TOP_PAD, 256 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest accepted value on 64-bit systems
  });
#endif
}

void releaseHeapAfterSolve() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace girdle
