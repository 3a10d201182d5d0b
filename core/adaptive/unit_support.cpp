#include "adaptive/unit_support.hpp"

#include "adaptive/fir_file.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace avcosim::adaptive {

std::optional<std::string> samplePeriodMismatch(double h, double sampleRate, const std::string& unitName) {
    const double period = 1.0 / sampleRate;
    if (std::abs(h - period) <= 1e-9 * period) return std::nullopt;
    std::ostringstream why;
    why.precision(12);
    why << unitName << " runs at " << sampleRate << " Hz and steps by exactly one sample period (" << period
        << " s); communication step " << h << " s refused";
    return why.str();
}

std::string resolveFileParameter(const std::string& fileName, const std::string& resourceDirectory) {
    const std::filesystem::path path(fileName);
    return (path.is_absolute() ? path : std::filesystem::path(resourceDirectory) / path).string();
}

std::vector<double> loadPathEstimate(const std::string& fileName, const std::string& resourceDirectory,
                                     const std::string& parameterName, double sampleRate) {
    if (fileName.empty())
        throw std::invalid_argument("parameter " + parameterName + " names no FIR file (set it to a .json or text file)");
    const std::string path = resolveFileParameter(fileName, resourceDirectory);
    try {
        FirModel model = readFirFile(path);
        requireSampleRate(model, sampleRate, path);
        return std::move(model.taps);
    } catch (const FirFileError& e) {
        throw FirFileError("parameter " + parameterName + ": " + e.what());
    }
}

}  // namespace avcosim::adaptive
