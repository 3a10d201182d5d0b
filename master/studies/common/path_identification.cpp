#include "master/studies/common/path_identification.hpp"

#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "master/studies/common/fmu_locator.hpp"
#include "master/studies/common/recorded_run.hpp"
#include "master/studies/common/study_systems.hpp"
#include "master/studies/common/unit_settings.hpp"
#include "master/system/ssd_writer.hpp"

namespace avcosim::master {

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
    system.folder = folder;
    system.components.push_back(adaptivePlant(settings.seed + 1000));
    const NlmsIdentifierSettings identifier{
        .filter = {.length = settings.length, .stepSize = settings.stepSize},
        .excitationStd = settings.excitationStd,
        .seed = settings.seed,
        .estimateFile = (folder / result.estimateFile).string(),
        .trueResponseFile = trueFile.empty() ? std::string() : (folder / trueFile).string()};
    system.components.push_back({"identifier",
                                 packedFmu("NlmsIdentifier").string(),
                                 {{"response", C::Input, real},
                                  {"excitation", C::Output, real},
                                  {"error", C::Output, real},
                                  {"misalignment", C::Output, real}},
                                 parameterBindings(identifier)});
    system.connections = {{"identifier", "excitation", "plant", path.input},
                          {"plant", path.output, "identifier", "response"}};
    system.defaultExperiment = {0.0, stopTime};
    const auto ssd = folder / (result.tag + ".ssd");
    writeSystemDescription(system, ssd);

    const std::string response = "plant." + path.output;
    const RecordedRun run = runRecorded(system, {{std::nullopt, stopTime, 1.0 / adaptive::studySampleRate},
                                                 Algorithm::Jacobi,
                                                 {"identifier.excitation", kErrorColumn, kMisalignmentColumn, response},
                                                 folder / result.csv});
    result.error = run.series.column(kErrorColumn);
    result.response = run.series.column(response);
    // The unit hands its estimate out as the file it writes when the run terminates.
    result.estimate = adaptive::readFirFile(folder / result.estimateFile).taps;
    return result;
}

}  // namespace avcosim::master
