#include "fmu_controllers/adaptive_common/path_parameter.hpp"

#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/study_sample_rate.hpp"

namespace avcosim::controllers {

std::vector<double> loadPathParameter(const fmi::Context& context, const std::string& fileName,
                                      const std::string& parameterName, const std::string& unitName) {
    const std::string where = unitName + ": parameter " + parameterName;
    if (fileName.empty()) throw fmi::UnitError(where + " names no FIR file (set it to a .json or text file)");
    try {
        const std::string path = context.resourceFile(fileName).string();
        adaptive::FirModel model = adaptive::readFirFile(path);
        adaptive::requireSampleRate(model, adaptive::studySampleRate, path);
        return std::move(model.taps);
    } catch (const std::exception& e) {  // FirFileError, or what reading the file threw
        throw fmi::UnitError(where + ": " + e.what());
    }
}

}  // namespace avcosim::controllers
