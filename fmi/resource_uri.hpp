// file: URIs to plain paths: FMI 2.0's fmuResourceLocation (§2.1.5) and file parameters
// written as URIs.
#pragma once

#include <string>
#include <string_view>

namespace avcosim::fmi {

// Whether `text` starts with the file: scheme (and so is meant as a URI, not a path).
bool isFileUri(std::string_view text);

// Accepts file:///abs, file:/abs and file://localhost/abs, with or without a trailing slash,
// decoding %XX escapes. Returns the absolute path without a trailing slash ("/" stays "/").
// Throws std::invalid_argument naming the URI for anything else (other schemes or hosts,
// relative paths, bad escapes, an encoded NUL).
std::string pathFromFileUri(std::string_view uri);

}  // namespace avcosim::fmi
