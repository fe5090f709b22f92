#pragma once
/// \file
/// What makes a path unfit to be read as a data file (a vehicle file, its matrices, a bridge
/// table, a road profile): not a regular file — a directory, a device such as /dev/zero that reads
/// without end, a FIFO that blocks forever — or larger than the caller's bound. Checked before a
/// byte is read, so that such a path is one clear line and not an endless read or bad_alloc.

#include <cstdint>
#include <string>

namespace vbi {

/// Empty when `path` is a regular file of at most `max_bytes`, else why not ("is not a regular
/// file (a directory, device or FIFO)", "is larger than 16 MiB"). A missing path is left to the
/// caller's own message (empty here).
std::string data_file_problem(const std::string& path, std::uintmax_t max_bytes);

}  // namespace vbi
