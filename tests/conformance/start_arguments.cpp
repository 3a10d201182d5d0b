#include "tests/conformance/start_arguments.hpp"

namespace avcosim::conformance {

std::optional<std::string> parseStarts(int argc, char** argv, int first, Starts& starts) {
    for (int i = first; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto eq = arg.find('=');
        if (eq == std::string::npos || eq == 0) return arg;
        starts.emplace_back(arg.substr(0, eq), arg.substr(eq + 1));
    }
    return std::nullopt;
}

}  // namespace avcosim::conformance
