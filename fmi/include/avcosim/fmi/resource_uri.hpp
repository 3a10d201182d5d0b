// fmuResourceLocation (a URI, FMI 2.0 §2.1.5) to the plain directory path a unit reads from.
#pragma once

#include <string>
#include <string_view>

namespace avcosim::fmi {

// Accepts file:///abs, file:/abs and file://localhost/abs, with or without a trailing slash,
// decoding %XX escapes. Returns the absolute path without a trailing slash ("/" stays "/").
// Throws std::invalid_argument naming the URI for anything else (other schemes or hosts,
// relative paths, bad escapes, an encoded NUL).
std::string resourceDirectoryFromUri(std::string_view uri);

}  // namespace avcosim::fmi
