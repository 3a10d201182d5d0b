#include "bench/adaptive/true_path_file.hpp"

#include "core/adaptive/fir_file.hpp"
#include "core/adaptive/study_sample_rate.hpp"
#include "master/studies/common/plant_paths.hpp"

namespace avcosim::bench {

std::string writeTruePathFile(const std::filesystem::path& folder, const std::string& key, std::size_t taps) {
    const auto file = folder / (key + ".json");
    adaptive::writeFirFile(file, {master::trueImpulseResponse(master::plantPath(key), taps), adaptive::studySampleRate});
    return file.string();
}

}  // namespace avcosim::bench
