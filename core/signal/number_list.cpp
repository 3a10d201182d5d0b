#include "core/signal/number_list.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace avcosim::signal {

namespace {
std::string_view trimmed(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\n\r");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t\n\r");
    return s.substr(first, last - first + 1);
}
}  // namespace

std::vector<double> parseNumberList(std::string_view text, std::string_view listName) {
    std::vector<double> values;
    if (trimmed(text).empty()) return values;
    std::size_t start = 0;
    while (true) {
        const auto comma = text.find(',', start);
        const auto item = trimmed(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        const auto position = std::to_string(values.size() + 1);
        if (item.empty())
            throw std::invalid_argument(std::string(listName) + ": item " + position + " is empty in \"" + std::string(text) + "\"");
        double value = 0.0;
        const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
        if (error != std::errc() || end != item.data() + item.size() || !std::isfinite(value))
            throw std::invalid_argument(std::string(listName) + ": item " + position + " \"" + std::string(item) +
                                        "\" is not a finite number");
        values.push_back(value);
        if (comma == std::string_view::npos) return values;
        start = comma + 1;
    }
}

}  // namespace avcosim::signal
