#pragma once
/// \file
/// How the process's allocator treats large blocks. glibc serves a block of at least the "mmap
/// threshold" (128 KiB) by mmap and gives it back to the system on free, but after the first
/// such free it raises the threshold to that block's size (up to 32 MiB). From then on the
/// vectors of a 10⁶-DOF bridge (8 MB each) come from the heap, and the ones the modal analysis
/// frees stay resident between live blocks: measured, 306 instead of 283 B a DOF of peak RSS at
/// 10⁶ DOFs (benchmarks/README.md). A fixed threshold keeps every large block mmapped.

namespace vbi {

/// Fixes glibc's mmap threshold at 128 KiB (its default) so that it no longer adapts; blocks
/// below it (everything a small bridge's time loop might touch) are unaffected. Called once by
/// programs, at start; a library does not change its host's allocator. No effect (and harmless)
/// on a C library without mallopt.
void keep_large_blocks_mapped();

}  // namespace vbi
