#pragma once
/// \file
/// Shortest round-trip text of a double, the text of every number in the output files.
///
/// write_shortest writes the same bytes as the plain std::to_chars(first, last, value) of C++17:
/// the fewest significant digits that read back (strtod, std::from_chars) as exactly `value`,
/// the closest of them to `value` (ties to an even last digit), in fixed notation or
/// scientific (`1e-05`, `1.5e+300`), whichever is shorter, fixed on a tie; `nan`, `-nan`,
/// `inf`, `-inf` for the others. It is only cheaper (benchmarks/README.md, "Process start and
/// the number formatter"): the digits come from Giulietti's Schubfach
/// algorithm with a 128-bit table of powers of ten (src/core/number_format.cpp) instead of
/// libstdc++'s general code, and nan, inf and the integers past 2^53 written in fixed notation
/// are left to std::to_chars. The output is a file format (golden files, the study store), so
/// identity with std::to_chars is tested bit pattern by bit pattern
/// (tests/core/number_format_test.cpp).

#include <cstddef>

namespace vbi {

/// The most characters write_shortest writes: `-2.2250738585072014e-308`.
inline constexpr std::size_t max_shortest_length = 24;

/// Writes the shortest round-trip text of `value` at `first` (no terminating NUL) and returns
/// the end of it; `first` must have room for max_shortest_length characters.
char* write_shortest(char* first, double value);

}  // namespace vbi
