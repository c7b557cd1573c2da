#pragma once
/// Small text helpers shared by parsers and messages.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace coral {

/// Levenshtein edit distance.
size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` (empty when none is reasonably close).
std::string closest_match(std::string_view word, std::span<const std::string> candidates);

/// Formats a double with up to `digits` significant digits (shortest form).
std::string format_number(double v, int digits = 10);

/// Splits on whitespace.
std::vector<std::string> split_whitespace(std::string_view s);

}  // namespace coral
