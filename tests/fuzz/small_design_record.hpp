// A robust design record with every kind of entry and tiny controllers: the design record
// target's controller files, and (as written by writeDesignRecord) its seed.
#pragma once

#include "core/robust_problem/robust_designs.hpp"

namespace avcosim::fuzz {

robust_problem::RobustDesigns smallDesignRecord();

}  // namespace avcosim::fuzz
