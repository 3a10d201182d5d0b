#include "studies/adaptive/path_identification.hpp"

#include "adaptive/fir_file.hpp"
#include "adaptive/unit_support.hpp"
#include "stepping/run_requests.hpp"
#include "studies/adaptive/study_systems.hpp"
#include "studies/fmu_locator.hpp"
#include "system/ssd_writer.hpp"

namespace avcosim::master::adaptive_study {

IdentifiedPath identifyPath(const std::filesystem::path& folder, const PlantPath& path,
                            const IdentificationSettings& settings, const std::string& trueFile) {
    using C = ConnectorKind;
    const auto real = SsdType::Real;
    IdentifiedPath result;
    result.tag = path.key + "_L" + std::to_string(settings.length);
    result.csv = result.tag + ".csv";
    result.estimateFile = result.tag + "_estimate.json";
    const double stopTime = double(settings.samples) / adaptive::studySampleRate;

    SystemDescription system;
    system.name = "identify_" + result.tag;
    system.components.push_back(adaptivePlant(settings.seed + 1000));
    std::vector<SsdParameter> parameters{
        {"length", SsdType::Integer, std::to_string(settings.length)},
        {"stepSize", real, parameterText(settings.stepSize)},
        {"excitationStd", real, parameterText(settings.excitationStd)},
        {"seed", SsdType::Integer, std::to_string(settings.seed)},
        {"estimateFile", SsdType::String, (folder / result.estimateFile).string()}};
    if (!trueFile.empty()) parameters.push_back({"trueResponseFile", SsdType::String, (folder / trueFile).string()});
    system.components.push_back({"identifier",
                                 packedFmu("NlmsIdentifier").string(),
                                 {{"response", C::Input, real},
                                  {"excitation", C::Output, real},
                                  {"error", C::Output, real},
                                  {"misalignment", C::Output, real}},
                                 std::move(parameters)});
    system.connections = {{"identifier", "excitation", "plant", path.input},
                          {"plant", path.output, "identifier", "response"}};
    system.defaultExperiment = {0.0, stopTime};
    const auto ssd = folder / (result.tag + ".ssd");
    writeSystemDescription(system, ssd);

    runSystemFile(ssd, {{std::nullopt, stopTime, 1.0 / adaptive::studySampleRate},
                        Algorithm::Jacobi,
                        {"identifier.excitation", kErrorColumn, kMisalignmentColumn, "plant." + path.output},
                        folder / result.csv});
    result.estimate = adaptive::readFirFile(folder / result.estimateFile).taps;
    return result;
}

}  // namespace avcosim::master::adaptive_study
