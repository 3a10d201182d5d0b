// Unpacking an FMU (a zip archive) into a directory.
#pragma once

#include <filesystem>

namespace avcosim::importer {

// Extracts every entry of `archive` below `directory`. Throws ImportError for an unreadable
// archive and for entries whose names are absolute or climb out with "..", before writing them.
void extractArchive(const std::filesystem::path& archive, const std::filesystem::path& directory);

}  // namespace avcosim::importer
