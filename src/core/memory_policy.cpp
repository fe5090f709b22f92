#include "vbi/core/memory_policy.hpp"

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace vbi {

void keep_large_blocks_mapped() {
#if defined(M_MMAP_THRESHOLD)  // glibc (and musl's stub); elsewhere nothing to do
  // Setting M_MMAP_THRESHOLD explicitly is what switches glibc's dynamic adjustment off.
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
#endif
}

}  // namespace vbi
