#include "vbi/core/memory_policy.hpp"

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace vbi {

void release_free_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace vbi
