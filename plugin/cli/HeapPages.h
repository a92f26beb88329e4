#pragma once
/// @file The hsm program backs its heap with transparent huge pages (docs/performance.md, "Page faults").
#include <cstddef>

namespace hsm::cli {

/// Makes the next `bytes` of heap growth come from one region advised for transparent huge
/// pages (madvise MADV_HUGEPAGE; used by the kernel when its THP mode is "madvise" or "always"):
/// allocations below `bytes` are taken from the heap rather than mapped one by one, the heap is
/// not trimmed back below it, and its first touch faults 2 MB pages instead of 4 kB ones. A hint:
/// where the kernel or glibc does not follow it, nothing changes but the speed. For this program
/// only — a library must not set its host's allocator options.
void adviseHugePagesForTheHeap(std::size_t bytes);

}  // namespace hsm::cli
