// Returning freed heap memory to the system (core/memory_policy.hpp).
#include "vbi/core/memory_policy.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <vector>

// AddressSanitizer replaces glibc's allocator (and holds freed blocks in quarantine): there is
// nothing of glibc's heap to trim.
#if defined(__SANITIZE_ADDRESS__)
#define VBI_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VBI_TEST_ASAN 1
#endif
#endif

#if defined(__GLIBC__) && !defined(VBI_TEST_ASAN)
#define VBI_TEST_GLIBC_HEAP 1
#endif

#if defined(VBI_TEST_GLIBC_HEAP)
namespace {

/// Resident set size [bytes] from /proc/self/statm (its second field, in pages).
long resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

}  // namespace
#endif

TEST_CASE("freed heap memory below a live block goes back to the system", "[core]") {
#if defined(VBI_TEST_GLIBC_HEAP)
  // 200 blocks of 64 KiB (below glibc's mmap threshold: from the heap), all freed but the last,
  // which pins the top of the heap so that free() alone cannot give the 12.5 MiB back.
  std::vector<char*> blocks;
  for (int i = 0; i < 200; ++i) {
    char* volatile block = static_cast<char*>(std::malloc(64 * 1024));
    REQUIRE(block != nullptr);
    for (int k = 0; k < 64 * 1024; k += 4096) block[k] = 1;  // resident
    blocks.push_back(static_cast<char*>(block));             // stored: the malloc cannot be elided
  }
  for (int i = 0; i < 199; ++i) std::free(blocks[static_cast<std::size_t>(i)]);
  const long before = resident_bytes();
  vbi::release_free_memory();
  const long after = resident_bytes();
  CHECK(before - after >= 10L * 1024 * 1024);
  std::free(blocks.back());
#else
  SUCCEED("no glibc allocator (or the sanitizer's in its place)");
#endif
}
