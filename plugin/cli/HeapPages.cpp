#include "HeapPages.h"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace hsm::cli {

void adviseHugePagesForTheHeap(std::size_t bytes)
{
    constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
    // Fixed thresholds: glibc's dynamic mmap threshold would map some blocks of the run apart
    // from the advised region, and a trim would hand the region back.
    if (bytes <= kHugePage) return;
    if (!mallopt(M_MMAP_THRESHOLD, static_cast<int>(bytes)) || !mallopt(M_TRIM_THRESHOLD, static_cast<int>(2 * bytes))) return;
    // Below the threshold, so from the heap (grown by sbrk); freed, it stays as the heap's top.
    const std::size_t size = bytes - kHugePage;
    void* block = std::malloc(size);
    if (!block) return;
    const auto begin = (reinterpret_cast<std::uintptr_t>(block) + kHugePage - 1) & ~(kHugePage - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(block) + size) & ~(kHugePage - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    std::free(block);
}

}  // namespace hsm::cli
