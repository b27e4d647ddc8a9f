// MUMPS, inside Ipopt, allocates and frees its factorisation workspace at every iteration.
// Under glibc's default policy the heap is trimmed back to the kernel after each free and
// regrown at the next factorisation, so the workspace is page-faulted in again every time:
// on the 701-frame abduction that kernel time was more than half of the solve (measured:
// 5.5 s of CPU against 2.4 s with the heap kept, same iterations). retainHeapForSolves()
// tells glibc to keep a generous pad at the top of the heap (M_TOP_PAD, 256 MiB) and to serve
// blocks up to 32 MiB from it (M_MMAP_THRESHOLD), once per process; releaseHeapAfterSolve()
// hands the unused part back when a solve ends. Without glibc both do nothing.
#pragma once

namespace girdle {

void retainHeapForSolves();
void releaseHeapAfterSolve();

}  // namespace girdle
