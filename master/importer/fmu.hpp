// A loaded FMU: unpacked to a private temporary directory, description parsed, shared library
// opened and every FMI 2.0 Co-Simulation function resolved. Shared by its instances.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "fmi/fmi2_abi.h"
#include "master/importer/model_description.hpp"

namespace avcosim::importer {

// The FMI 2.0 Co-Simulation functions of one shared library. Those behind a capability flag the
// description sets false (FMU state, serialisation, directional and input/output derivatives,
// cancelStep) are null when the library leaves them out.
struct Fmi2Functions {
    fmi2GetTypesPlatformTYPE* getTypesPlatform = nullptr;
    fmi2GetVersionTYPE* getVersion = nullptr;
    fmi2SetDebugLoggingTYPE* setDebugLogging = nullptr;
    fmi2InstantiateTYPE* instantiate = nullptr;
    fmi2FreeInstanceTYPE* freeInstance = nullptr;
    fmi2SetupExperimentTYPE* setupExperiment = nullptr;
    fmi2EnterInitializationModeTYPE* enterInitializationMode = nullptr;
    fmi2ExitInitializationModeTYPE* exitInitializationMode = nullptr;
    fmi2TerminateTYPE* terminate = nullptr;
    fmi2ResetTYPE* reset = nullptr;
    fmi2GetRealTYPE* getReal = nullptr;
    fmi2GetIntegerTYPE* getInteger = nullptr;
    fmi2GetBooleanTYPE* getBoolean = nullptr;
    fmi2GetStringTYPE* getString = nullptr;
    fmi2SetRealTYPE* setReal = nullptr;
    fmi2SetIntegerTYPE* setInteger = nullptr;
    fmi2SetBooleanTYPE* setBoolean = nullptr;
    fmi2SetStringTYPE* setString = nullptr;
    fmi2GetFMUstateTYPE* getFMUstate = nullptr;
    fmi2SetFMUstateTYPE* setFMUstate = nullptr;
    fmi2FreeFMUstateTYPE* freeFMUstate = nullptr;
    fmi2SerializedFMUstateSizeTYPE* serializedFMUstateSize = nullptr;
    fmi2SerializeFMUstateTYPE* serializeFMUstate = nullptr;
    fmi2DeSerializeFMUstateTYPE* deSerializeFMUstate = nullptr;
    fmi2GetDirectionalDerivativeTYPE* getDirectionalDerivative = nullptr;
    fmi2SetRealInputDerivativesTYPE* setRealInputDerivatives = nullptr;
    fmi2GetRealOutputDerivativesTYPE* getRealOutputDerivatives = nullptr;
    fmi2DoStepTYPE* doStep = nullptr;
    fmi2CancelStepTYPE* cancelStep = nullptr;
    fmi2GetStatusTYPE* getStatus = nullptr;
    fmi2GetRealStatusTYPE* getRealStatus = nullptr;
    fmi2GetIntegerStatusTYPE* getIntegerStatus = nullptr;
    fmi2GetBooleanStatusTYPE* getBooleanStatus = nullptr;
    fmi2GetStringStatusTYPE* getStringStatus = nullptr;
};

class Fmu {
public:
    // Throws ImportError: unreadable or unsafe archive, bad description, missing library, or
    // the list of required fmi2* functions the library lacks.
    static std::shared_ptr<Fmu> load(const std::filesystem::path& fmuFile);
    ~Fmu();
    Fmu(const Fmu&) = delete;
    Fmu& operator=(const Fmu&) = delete;

    const ModelDescription& description() const { return description_; }
    const std::string& resourceUri() const { return resourceUri_; }  // "file:///.../resources/"
    const std::filesystem::path& directory() const { return directory_; }
    // The unpacked resources/ folder (which may be absent from the archive): its files live as
    // long as this Fmu.
    std::filesystem::path resourceDirectory() const { return directory_ / "resources"; }
    const Fmi2Functions& functions() const { return functions_; }
    const std::filesystem::path& file() const { return file_; }
    // Whether a call to one of its instances returned fmi2Fatal: FMI 2.0 then allows no further
    // call to any of them.
    bool fatal() const { return fatal_; }
    void setFatal() { fatal_ = true; }

private:
    Fmu() = default;
    std::filesystem::path file_;
    std::filesystem::path directory_;
    ModelDescription description_;
    std::string resourceUri_;
    void* library_ = nullptr;
    Fmi2Functions functions_;
    bool fatal_ = false;
};

// "file:///abs/path/" with every byte outside the unreserved set and '/' percent-encoded.
std::string fileUri(const std::filesystem::path& directory);

}  // namespace avcosim::importer
