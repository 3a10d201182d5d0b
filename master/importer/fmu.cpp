#include "master/importer/fmu.hpp"

#include <cstdlib>
#include <dlfcn.h>

#include "master/importer/archive.hpp"
#include "master/importer/import_error.hpp"

namespace avcosim::importer {

namespace {

std::filesystem::path makePrivateDirectory() {
    std::string pattern = (std::filesystem::temp_directory_path() / "avcosim-fmu-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr)
        throw ImportError("cannot create a temporary directory from " + pattern);
    return pattern;
}

// `required`: the standard requires every function of the interface, but FMUs in use leave out
// some whose capability flag is false; those stay null and Instance refuses to call them.
template <class F>
void resolve(void* library, const char* name, F*& function, std::string& missing, bool required = true) {
    function = reinterpret_cast<F*>(dlsym(library, name));
    if (function == nullptr && required) missing += std::string(missing.empty() ? "" : ", ") + name;
}

void resolveAll(void* library, const ModelDescription& md, Fmi2Functions& f, const std::string& where) {
    std::string missing;
    resolve(library, "fmi2GetTypesPlatform", f.getTypesPlatform, missing);
    resolve(library, "fmi2GetVersion", f.getVersion, missing);
    resolve(library, "fmi2SetDebugLogging", f.setDebugLogging, missing);
    resolve(library, "fmi2Instantiate", f.instantiate, missing);
    resolve(library, "fmi2FreeInstance", f.freeInstance, missing);
    resolve(library, "fmi2SetupExperiment", f.setupExperiment, missing);
    resolve(library, "fmi2EnterInitializationMode", f.enterInitializationMode, missing);
    resolve(library, "fmi2ExitInitializationMode", f.exitInitializationMode, missing);
    resolve(library, "fmi2Terminate", f.terminate, missing);
    resolve(library, "fmi2Reset", f.reset, missing);
    resolve(library, "fmi2GetReal", f.getReal, missing);
    resolve(library, "fmi2GetInteger", f.getInteger, missing);
    resolve(library, "fmi2GetBoolean", f.getBoolean, missing);
    resolve(library, "fmi2GetString", f.getString, missing);
    resolve(library, "fmi2SetReal", f.setReal, missing);
    resolve(library, "fmi2SetInteger", f.setInteger, missing);
    resolve(library, "fmi2SetBoolean", f.setBoolean, missing);
    resolve(library, "fmi2SetString", f.setString, missing);
    resolve(library, "fmi2GetFMUstate", f.getFMUstate, missing, md.canGetAndSetFMUstate);
    resolve(library, "fmi2SetFMUstate", f.setFMUstate, missing, md.canGetAndSetFMUstate);
    resolve(library, "fmi2FreeFMUstate", f.freeFMUstate, missing, md.canGetAndSetFMUstate);
    resolve(library, "fmi2SerializedFMUstateSize", f.serializedFMUstateSize, missing, md.canSerializeFMUstate);
    resolve(library, "fmi2SerializeFMUstate", f.serializeFMUstate, missing, md.canSerializeFMUstate);
    resolve(library, "fmi2DeSerializeFMUstate", f.deSerializeFMUstate, missing, md.canSerializeFMUstate);
    resolve(library, "fmi2GetDirectionalDerivative", f.getDirectionalDerivative, missing,
            md.providesDirectionalDerivative);
    resolve(library, "fmi2SetRealInputDerivatives", f.setRealInputDerivatives, missing, md.canInterpolateInputs);
    resolve(library, "fmi2GetRealOutputDerivatives", f.getRealOutputDerivatives, missing,
            md.maxOutputDerivativeOrder > 0);
    resolve(library, "fmi2DoStep", f.doStep, missing);
    resolve(library, "fmi2CancelStep", f.cancelStep, missing, md.canRunAsynchronuously);
    resolve(library, "fmi2GetStatus", f.getStatus, missing);
    resolve(library, "fmi2GetRealStatus", f.getRealStatus, missing);
    resolve(library, "fmi2GetIntegerStatus", f.getIntegerStatus, missing);
    resolve(library, "fmi2GetBooleanStatus", f.getBooleanStatus, missing);
    resolve(library, "fmi2GetStringStatus", f.getStringStatus, missing);
    if (!missing.empty()) throw ImportError(where + " does not export: " + missing);
}

}  // namespace

std::string fileUri(const std::filesystem::path& directory) {
    static constexpr char hex[] = "0123456789ABCDEF";
    std::string uri = "file://";
    for (const unsigned char c : std::filesystem::absolute(directory).string()) {
        const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                           c == '_' || c == '.' || c == '~' || c == '/';
        if (plain) {
            uri += static_cast<char>(c);
        } else {
            uri += '%';
            uri += hex[c >> 4];
            uri += hex[c & 15];
        }
    }
    if (uri.back() != '/') uri += '/';
    return uri;
}

std::shared_ptr<Fmu> Fmu::load(const std::filesystem::path& fmuFile) {
    if (!std::filesystem::is_regular_file(fmuFile)) throw ImportError(fmuFile.string() + ": no such FMU file");
    std::shared_ptr<Fmu> fmu(new Fmu());
    fmu->file_ = fmuFile;
    fmu->directory_ = makePrivateDirectory();  // removed by ~Fmu, also when loading fails below
    extractArchive(fmuFile, fmu->directory_);
    const auto descriptionFile = fmu->directory_ / "modelDescription.xml";
    if (!std::filesystem::exists(descriptionFile))
        throw ImportError(fmuFile.string() + ": no modelDescription.xml at the archive root");
    fmu->description_ = parseModelDescription(descriptionFile);
    fmu->resourceUri_ = fileUri(fmu->directory_ / "resources");
    const auto library = fmu->directory_ / "binaries" / "linux64" / (fmu->description_.modelIdentifier + ".so");
    if (!std::filesystem::exists(library))
        throw ImportError(fmuFile.string() + ": no binaries/linux64/" + fmu->description_.modelIdentifier + ".so");
    fmu->library_ = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (fmu->library_ == nullptr) throw ImportError(fmuFile.string() + ": dlopen failed: " + dlerror());
    resolveAll(fmu->library_, fmu->description_, fmu->functions_, fmuFile.string() + " (" + library.filename().string() + ")");
    return fmu;
}

Fmu::~Fmu() {
    if (library_ != nullptr) dlclose(library_);
    std::error_code ignored;  // a destructor cannot report; a left-over temp dir is harmless
    if (!directory_.empty()) std::filesystem::remove_all(directory_, ignored);
}

}  // namespace avcosim::importer
