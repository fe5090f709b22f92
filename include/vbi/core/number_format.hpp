#pragma once
/// \file
/// Shortest round-trip text of a double, the text of every number in the output files.
///
/// write_shortest writes what the plain std::to_chars(first, last, value) of C++17 writes (it is
/// that call): the fewest significant digits that read back (strtod, std::from_chars) as exactly
/// `value`, the closest of them to `value`, in fixed notation or scientific (`1e-05`,
/// `1.5e+300`), whichever is shorter, fixed on a tie; `0`, `-0`, `nan`, `-nan`, `inf`, `-inf`
/// for the others. An integer from 2^53 on that is written in fixed notation is spelt as its
/// exact value (`1092421614902784425984`, as long as its shortest digits padded with zeros).
/// One text for one double, in every thread, rank and resumed run of a binary
/// (tests/core/number_format_test.cpp checks the round trip, the shortness and the spelling).

#include <cstddef>

namespace vbi {

/// The most characters write_shortest writes: `-2.2250738585072014e-308` (17 digits, a point,
/// `e`, two signs and a three-digit exponent; a fixed text is written only where it is not
/// longer than the scientific one).
inline constexpr std::size_t max_shortest_length = 24;

/// Writes the shortest round-trip text of `value` at `first` (no terminating NUL) and returns
/// the end of it; `first` must have room for max_shortest_length characters.
char* write_shortest(char* first, double value);

}  // namespace vbi
