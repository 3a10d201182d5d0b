#include "master/importer/archive.hpp"

#include <fstream>
#include <memory>
#include <zip.h>

#include "master/importer/import_error.hpp"

namespace avcosim::importer {

namespace {

struct ZipCloser {
    void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
    void operator()(zip_file_t* f) const { zip_fclose(f); }
};

bool safeEntryName(const std::string& name) {
    if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos) return false;
    for (const auto& part : std::filesystem::path(name))
        if (part == "..") return false;
    return true;
}

}  // namespace

void extractArchive(const std::filesystem::path& archive, const std::filesystem::path& directory) {
    const std::string where = archive.string();
    int error = 0;
    std::unique_ptr<zip_t, ZipCloser> zip(zip_open(where.c_str(), ZIP_RDONLY, &error));
    if (!zip) {
        zip_error_t ze;
        zip_error_init_with_code(&ze, error);
        const std::string why = zip_error_strerror(&ze);
        zip_error_fini(&ze);
        throw ImportError(where + ": cannot open as a zip archive: " + why);
    }
    const zip_int64_t count = zip_get_num_entries(zip.get(), 0);
    for (zip_int64_t i = 0; i < count; ++i) {
        const char* raw = zip_get_name(zip.get(), static_cast<zip_uint64_t>(i), 0);
        const std::string name = raw != nullptr ? raw : "";
        if (!safeEntryName(name))
            throw ImportError(where + ": entry '" + name + "' has an absolute or escaping path; refusing to unpack");
        const std::filesystem::path target = directory / name;
        if (name.back() == '/') {
            std::filesystem::create_directories(target);
            continue;
        }
        std::filesystem::create_directories(target.parent_path());
        std::unique_ptr<zip_file_t, ZipFileCloser> in(zip_fopen_index(zip.get(), static_cast<zip_uint64_t>(i), 0));
        if (!in) throw ImportError(where + ": cannot read entry '" + name + "': " + zip_strerror(zip.get()));
        std::ofstream out(target, std::ios::binary);
        char buffer[1 << 15];
        zip_int64_t n = 0;
        while ((n = zip_fread(in.get(), buffer, sizeof buffer)) > 0) out.write(buffer, n);
        if (n < 0) throw ImportError(where + ": entry '" + name + "' is corrupt");
        if (!out) throw ImportError(where + ": cannot write " + target.string());
    }
}

}  // namespace avcosim::importer
