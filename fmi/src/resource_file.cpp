// Context::resourceFile (declared in unit.hpp): the one rule by which every unit finds the file
// a parameter names.
#include <stdexcept>

#include "fmi/resource_uri.hpp"
#include "fmi/unit.hpp"

namespace avcosim::fmi {

std::filesystem::path Context::resourceFile(std::string_view name) const {
    if (name.empty()) throw UnitError("no file named (the file parameter is empty)");
    if (isFileUri(name)) {
        try {
            return pathFromFileUri(name);
        } catch (const std::invalid_argument& e) {
            throw UnitError(e.what());
        }
    }
    const std::filesystem::path path(name);
    if (path.is_absolute()) return path;
    if (resourceDirectory().empty())
        throw UnitError("'" + std::string(name) + "' is relative to the FMU's resources/ folder, but the importer "
                        "gave no resource location");
    return std::filesystem::path(resourceDirectory()) / path;
}

}  // namespace avcosim::fmi
