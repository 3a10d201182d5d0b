// An FMI 3.0 Co-Simulation FMU under test: unpacked to a private temporary folder, its
// description read, its library opened and every fmi3* function resolved. The function table is
// public for the FMI 3.0-only checks.
#pragma once

#include "fmi/fmi3_abi.h"
#include "tests/conformance/tested_fmu.hpp"

namespace avcosim::conformance {

struct Fmi3Functions {
#define AVCOSIM_FMI3_POINTER(name) fmi3##name##TYPE* name = nullptr;
    AVCOSIM_FMI3_FUNCTIONS(AVCOSIM_FMI3_POINTER)
#undef AVCOSIM_FMI3_POINTER
};

// What an instance's logMessage callback receives: the instance environment points to one.
struct Fmi3Messages {
    std::vector<std::string> lines;
};
void collectFmi3Message(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
                        fmi3String message);

class Fmi3TestedFmu final : public TestedFmu {
public:
    // Throws std::runtime_error: unreadable archive, a description that is not FMI 3.0
    // Co-Simulation or uses types the suite does not know, a missing library or function.
    explicit Fmi3TestedFmu(const std::filesystem::path& fmu);
    ~Fmi3TestedFmu() override;
    Fmi3TestedFmu(const Fmi3TestedFmu&) = delete;
    Fmi3TestedFmu& operator=(const Fmi3TestedFmu&) = delete;

    const TestedDescription& description() const override { return description_; }
    std::filesystem::path resourceDirectory() const override { return directory_ / "resources"; }
    std::unique_ptr<TestedInstance> instantiate(const std::string& instanceName) override;

    const Fmi3Functions& functions() const { return functions_; }
    // The unpacked resources/ folder, with a trailing separator, as resourcePath wants it.
    const std::string& resourcePath() const { return resourcePath_; }

private:
    void release();  // closes the library and removes the unpacked folder

    std::filesystem::path directory_;
    TestedDescription description_;
    std::string resourcePath_;
    void* library_ = nullptr;
    Fmi3Functions functions_;
};

}  // namespace avcosim::conformance
