#pragma once
/// \file
/// Reading numbers and items from text, without a parameter key: what the configuration keys
/// (core/parameter_list.hpp) and the data files of other layers (vehicle/multibody_file.hpp, road
/// files) share. The keyed forms that throw the one-line InputError live in core/parameter_list.

#include <optional>
#include <string>
#include <vector>

namespace vbi {

/// `text` without leading and trailing blanks (space, tab, CR, LF).
std::string trim(const std::string& text);

/// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past
/// U+10FFFF), as JSON text must be.
bool is_utf8(const std::string& text);

/// The trimmed `text` as a finite decimal number (std::strtod, hexadecimal refused), or nullopt.
std::optional<double> as_finite_number(const std::string& text);

/// Whether the trimmed `text` is written in hexadecimal ([+-]0x...), which strtod would read.
bool is_hexadecimal(const std::string& text);

/// The whole of `text` as a number (std::from_chars), or nullopt: whether a value is a number,
/// where both are allowed (a study level, an axis value).
std::optional<double> as_number(const std::string& text);

/// The items with `separator` between them.
std::string join(const std::vector<std::string>& items, const std::string& separator);

/// The candidates closest to `word` in edit distance (insertions, deletions, substitutions and
/// swaps of neighbours, case ignored), nearest first, for a "did you mean" hint: only those within
/// a third of the word's length (at least 1, at most 3 edits), at most `max_count` of them.
std::vector<std::string> nearest_words(const std::string& word,
                                       const std::vector<std::string>& candidates,
                                       std::size_t max_count = 3);

/// "; did you mean X?" / "; did you mean X or Y?" for nearest_words, or empty when none is near.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

/// The values as shortest round-trip numbers (format_number) with `separator` between them.
std::string join_numbers(const std::vector<double>& values, const std::string& separator = ",");

}  // namespace vbi
