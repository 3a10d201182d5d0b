// Strict parsing of comma-separated numbers, as given in String parameters ("1, 2.5, 1e-3").
#pragma once

#include <string_view>
#include <vector>

namespace avcosim::signal {

// Spaces around the numbers are allowed; an empty text gives an empty list. Anything else (an
// empty item, trailing characters, a non-finite number) throws std::invalid_argument naming
// listName and the offending item.
std::vector<double> parseNumberList(std::string_view text, std::string_view listName);

}  // namespace avcosim::signal
