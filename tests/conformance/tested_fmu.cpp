#include "tests/conformance/tested_fmu.hpp"

#include <stdexcept>
#include <tinyxml2.h>
#include <zip.h>

#include "tests/conformance/fmi2_tested_fmu.hpp"
#include "tests/conformance/fmi3_tested_fmu.hpp"

namespace avcosim::conformance {

const char* toString(Status status) {
    switch (status) {
    case Status::ok: return "OK";
    case Status::warning: return "Warning";
    case Status::discard: return "Discard";
    case Status::error: return "Error";
    case Status::fatal: return "Fatal";
    case Status::pending: return "Pending";
    }
    return "?";
}

const TestedVariable* TestedDescription::find(std::string_view name) const {
    for (const TestedVariable& v : variables)
        if (v.name == name) return &v;
    return nullptr;
}

namespace {

// The fmiVersion attribute of the archive's modelDescription.xml, read without unpacking it all.
std::string fmiVersion(const std::filesystem::path& fmu) {
    int error = 0;
    zip_t* archive = zip_open(fmu.c_str(), ZIP_RDONLY, &error);
    if (archive == nullptr) throw std::runtime_error(fmu.string() + ": not a readable zip archive");
    std::string text;
    if (zip_file_t* file = zip_fopen(archive, "modelDescription.xml", 0)) {
        char buffer[4096];
        zip_int64_t n = 0;
        while ((n = zip_fread(file, buffer, sizeof buffer)) > 0)
            text.append(buffer, static_cast<std::size_t>(n));
        zip_fclose(file);
    }
    zip_close(archive);
    tinyxml2::XMLDocument doc;
    const char* version = nullptr;
    if (doc.Parse(text.data(), text.size()) == tinyxml2::XML_SUCCESS && doc.RootElement() != nullptr)
        version = doc.RootElement()->Attribute("fmiVersion");
    if (version == nullptr) throw std::runtime_error(fmu.string() + ": no modelDescription.xml stating its fmiVersion");
    return version;
}

}  // namespace

std::shared_ptr<TestedFmu> TestedFmu::load(const std::filesystem::path& fmu) {
    const std::string version = fmiVersion(fmu);
    if (version == "2.0") return std::make_shared<Fmi2TestedFmu>(fmu);
    if (version.rfind("3.", 0) == 0) return std::make_shared<Fmi3TestedFmu>(fmu);
    throw std::runtime_error(fmu.string() + ": fmiVersion " + version + " is neither 2.0 nor 3.x");
}

}  // namespace avcosim::conformance
