// The robust study's designs as files: each controller in the LtiController format
// (<key>.json); in designs.json, what the study reports about how they were made (the H-infinity
// figures, each DK log, each mu-vs-order curve) and the numerical libraries they were made with;
// in design_run.json, what differs from run to run (the threads of the frequency sweeps, the
// design times). Two runs on one machine give byte-identical <key>.json and designs.json. The
// build writes the record once; the FMUs pack its controllers and the study reads it back, so that
// the study analyses exactly the controllers the units run, without designing them a second time.
#pragma once

#include "core/robust_problem/robust_designs.hpp"

#include <filesystem>

namespace avcosim::robust_problem {

// Writes designs.json, design_run.json and one <key>.json per controller into folder (created if
// missing).
void writeDesignRecord(const RobustDesigns& designs, const std::filesystem::path& folder);

// Reads what writeDesignRecord wrote. The result holds every figure written; of the H-infinity
// synthesis and the DK runs it holds no systems other than the controllers. Throws
// std::runtime_error naming the file (of the three) when it is missing or unreadable, std::invalid_argument
// when it is malformed.
RobustDesigns readDesignRecord(const std::filesystem::path& folder);

}  // namespace avcosim::robust_problem
