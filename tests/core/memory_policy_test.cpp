// The allocator policy of vbi's programs (core/memory_policy.hpp).
#include "vbi/core/memory_policy.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

TEST_CASE("a large block freed once is mapped again, not served from the heap", "[core]") {
#if defined(__GLIBC__) && defined(M_MMAP_THRESHOLD)
  vbi::keep_large_blocks_mapped();
  // glibc's default would raise its mmap threshold to 8 MiB at the first free below, and serve
  // the second block from the heap, where freed bridge-sized arrays stay resident.
  const std::size_t bytes = std::size_t{8} << 20;
  // volatile pointers and a write: the compiler may not elide an unused malloc/free pair.
  char* volatile first = static_cast<char*>(std::malloc(bytes));
  REQUIRE(first != nullptr);
  first[0] = 1;
  std::free(first);
  const int mapped_before = mallinfo2().hblks;
  char* volatile second = static_cast<char*>(std::malloc(bytes));
  REQUIRE(second != nullptr);
  second[0] = 1;
  CHECK(mallinfo2().hblks == mapped_before + 1);
  std::free(second);
#else
  SUCCEED("no glibc allocator to configure");
#endif
}
