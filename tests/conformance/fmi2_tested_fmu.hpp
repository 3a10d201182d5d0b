// An FMI 2.0 FMU under test, loaded by the master's importer; its function table is public for
// the FMI 2.0-only checks.
#pragma once

#include "master/importer/fmu.hpp"
#include "tests/conformance/tested_fmu.hpp"

namespace avcosim::conformance {

class Fmi2TestedFmu final : public TestedFmu {
public:
    explicit Fmi2TestedFmu(const std::filesystem::path& fmu);
    const TestedDescription& description() const override { return description_; }
    std::filesystem::path resourceDirectory() const override { return fmu_->resourceDirectory(); }
    std::unique_ptr<TestedInstance> instantiate(const std::string& instanceName) override;

    const importer::Fmi2Functions& functions() const { return fmu_->functions(); }
    const std::string& resourceUri() const { return fmu_->resourceUri(); }

private:
    std::shared_ptr<importer::Fmu> fmu_;
    TestedDescription description_;
};

}  // namespace avcosim::conformance
