#pragma once
/// \file
/// Giving freed memory back to the system before a large allocation. glibc serves a block of at
/// least its "mmap threshold" by mmap and returns it to the system on free, but after the first
/// such free it raises the threshold to that block's size (up to 32 MiB). From then on the
/// vectors and factors of a 10⁶-DOF bridge (8–32 MB each) come from the heap, and the ones an
/// earlier phase freed stay resident in holes between live blocks, raising the peak RSS of a
/// 10⁶-DOF bridge by about a tenth. Fixing the threshold instead (mallopt) costs page faults in
/// every 10⁶-DOF modal analysis (Eigen's product buffers, then mapped anew at every call).

namespace vbi {

/// Returns the free pages inside the heap to the system (glibc's malloc_trim(0)): what the modal
/// analysis calls before it allocates the Lanczos basis, the largest block of a run. Costs a
/// walk of the allocator's free lists (well under a millisecond); a no-op without glibc.
void release_free_memory();

}  // namespace vbi
