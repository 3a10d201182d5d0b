#include "master/studies/common/recorded_run.hpp"

#include <array>
#include <chrono>

namespace avcosim::master {

RecordedRun runRecorded(const SystemDescription& system, const RunRequest& request) {
    RecordedRun run;
    const std::array<Observer*, 1> observers{&run.series};
    const auto start = std::chrono::steady_clock::now();
    run.summary = runSystem(system, request, observers);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return run;
}

}  // namespace avcosim::master
