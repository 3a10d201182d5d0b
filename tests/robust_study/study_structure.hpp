// The robust-study structure the tests build on (the URDF shipped with the plant unit).
#pragma once

#include "core/plant/structure_loader.hpp"

namespace avcosim::robust_problem::testing {

inline const plant::Structure& robustStudyStructure() {
    static const plant::Structure structure = plant::loadStructure(ROBUST_STUDY_URDF);
    return structure;
}

}  // namespace avcosim::robust_problem::testing
