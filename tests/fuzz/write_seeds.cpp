// fuzz_write_seeds FOLDER: writes the seed corpus of every fuzz target into FOLDER/<target>/
// (tests/fuzz/corpus in the tree; the target fuzz_seeds of the build rewrites it): the project's
// own structure, system, controller, FIR and model description files, a small design record, a
// small FMU archive, and for each unit kind its serialised FMU state after 0, 1 and 7 steps.
#include "tests/fuzz/fuzz_target.hpp"
#include "tests/fuzz/small_design_record.hpp"
#include "tests/fuzz/unit_kinds.hpp"

#include "master/importer/instance.hpp"
#include "core/robust_problem/design_record.hpp"

#include <zip.h>

#include <fstream>
#include <iostream>
#include <stdexcept>

namespace {

using namespace avcosim;
namespace fs = std::filesystem;

const fs::path kSource = AVCOSIM_SOURCE_DIR;

fs::path targetFolder(const fs::path& corpus, const std::string& target) {
    const fs::path folder = corpus / target;
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

void copyInto(const fs::path& folder, const std::vector<fs::path>& files) {
    for (const auto& file : files) fs::copy_file(kSource / file, folder / file.filename());
}

void writeFile(const fs::path& file, const std::string& bytes) {
    std::ofstream out(file, std::ios::binary);
    out << bytes;
    if (!out) throw std::runtime_error("cannot write " + file.string());
}

// A zip of the given entries (name, contents), as an FMU archive is laid out.
void writeArchive(const fs::path& file, const std::vector<std::pair<std::string, std::string>>& entries) {
    int error = 0;
    zip_t* z = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
    if (z == nullptr) throw std::runtime_error("cannot create " + file.string());
    for (const auto& [name, contents] : entries) {
        if (name.back() == '/') {
            if (zip_dir_add(z, name.c_str(), ZIP_FL_ENC_UTF_8) < 0) throw std::runtime_error("cannot add " + name);
            continue;
        }
        zip_source_t* source = zip_source_buffer(z, contents.data(), contents.size(), 0);
        if (source == nullptr || zip_file_add(z, name.c_str(), source, ZIP_FL_OVERWRITE) < 0)
            throw std::runtime_error("cannot add " + name + " to " + file.string());
    }
    if (zip_close(z) != 0) throw std::runtime_error("cannot write " + file.string());
}

std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeUnitStates(const fs::path& corpus, const fuzz::UnitKind& kind) {
    const fs::path folder = targetFolder(corpus, "state_" + kind.id);
    const auto fmu = importer::Fmu::load(fuzz::fmuFile(kind));
    importer::Instance instance(fmu, "seed");
    instance.setupExperiment(0.0);
    for (const auto& [name, value] : kind.starts) instance.setStart(name, value);
    instance.enterInitializationMode();
    instance.exitInitializationMode();
    int stepped = 0;
    for (const int steps : {0, 1, 7}) {
        for (; stepped < steps; ++stepped) instance.doStep(stepped * kind.step, kind.step);
        fmi2FMUstate state = instance.getState();
        const std::vector<char> bytes = instance.serializeState(state);
        instance.freeState(state);
        writeFile(folder / ("after_" + std::to_string(steps) + "_steps"), std::string(bytes.begin(), bytes.end()));
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: fuzz_write_seeds CORPUS_FOLDER\n";
        return 2;
    }
    try {
        const fs::path corpus = argv[1];
        copyInto(targetFolder(corpus, "urdf_structure"),
                 {"fmu_plant/resources/robust_study.urdf", "fmu_plant/resources/adaptive_study.urdf"});
        copyInto(targetFolder(corpus, "ssd"), {"master/systems/closed_loop.ssd"});
        const fs::path stateSpace = targetFolder(corpus, "state_space_json");
        copyInto(stateSpace, {"fmu_controllers/lti_controller/resources/example_gain.json"});
        copyInto(targetFolder(corpus, "model_description"),
                 {"modelDescription/LtiController.xml", "tests/foreign_fmu/units/Faulty.xml",
                  "tests/foreign_fmu/units/Stair.xml"});
        // The FIR target's first byte chooses the format: odd JSON, even text.
        const fs::path fir = targetFolder(corpus, "fir_file");
        writeFile(fir / "taps.json", "\x01" + slurp(kSource / "fmu_controllers/fxlms/conformance_secondary_path.json"));
        writeFile(fir / "taps.txt", std::string("\x02") + "# sample_rate: 1600\n0\n0.5\n\n# late taps\n0.25\n0.125\n");

        const fs::path record = targetFolder(corpus, "design_record");
        const fs::path written = fuzz::scratchFolder() / "design_record_seed";
        robust_problem::writeDesignRecord(fuzz::smallDesignRecord(), written);
        fs::copy_file(written / "designs.json", record / "designs.json");
        writeFile(stateSpace / "tiny_controller.json",
                  slurp(written / "hinf.json"));

        writeArchive(targetFolder(corpus, "fmu_archive") / "faulty.fmu",
                     {{"modelDescription.xml", slurp(kSource / "tests/foreign_fmu/units/Faulty.xml")},
                      {"resources/", ""},
                      {"resources/gain.json", slurp(kSource / "fmu_controllers/lti_controller/resources/example_gain.json")}});

        for (const auto& kind : fuzz::unitKinds()) writeUnitStates(corpus, kind);
    } catch (const std::exception& e) {
        std::cerr << "fuzz_write_seeds: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
