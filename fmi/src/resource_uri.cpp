#include "fmi/resource_uri.hpp"

#include <stdexcept>

namespace avcosim::fmi {

namespace {

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string percentDecode(std::string_view text, std::string_view uri) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            out += text[i];
            continue;
        }
        const int hi = i + 2 < text.size() ? hexValue(text[i + 1]) : -1;
        const int lo = i + 2 < text.size() ? hexValue(text[i + 2]) : -1;
        if (hi < 0 || lo < 0)
            throw std::invalid_argument("resource URI '" + std::string(uri) + "' has a bad %-escape at position " +
                                        std::to_string(i));
        const char decoded = static_cast<char>(hi * 16 + lo);
        if (decoded == '\0')
            throw std::invalid_argument("resource URI '" + std::string(uri) + "' encodes a NUL character");
        out += decoded;
        i += 2;
    }
    return out;
}

}  // namespace

constexpr std::string_view fileScheme = "file:";

bool isFileUri(std::string_view text) { return text.substr(0, fileScheme.size()) == fileScheme; }

std::string pathFromFileUri(std::string_view uri) {
    if (!isFileUri(uri)) throw std::invalid_argument("resource URI '" + std::string(uri) + "' is not a file: URI");
    std::string_view rest = uri.substr(fileScheme.size());
    if (rest.substr(0, 2) == "//") {
        // An authority follows: empty (file:///abs) or localhost.
        rest.remove_prefix(2);
        const std::size_t slash = rest.find('/');
        const std::string_view host = rest.substr(0, slash);
        if (host != "" && host != "localhost")
            throw std::invalid_argument("resource URI '" + std::string(uri) + "' names host '" + std::string(host) +
                                        "'; only local files are supported");
        rest = slash == std::string_view::npos ? std::string_view{} : rest.substr(slash);
    }
    if (rest.empty() || rest.front() != '/')
        throw std::invalid_argument("resource URI '" + std::string(uri) + "' does not hold an absolute path");
    std::string path = percentDecode(rest, uri);
    while (path.size() > 1 && path.back() == '/') path.pop_back();
    return path;
}

}  // namespace avcosim::fmi
