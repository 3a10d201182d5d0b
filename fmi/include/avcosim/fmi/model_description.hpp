// The FMI 2.0 modelDescription.xml of a unit, generated from its registration: the unit's C++
// is the single source of truth, the checked-in XML is compared with this text.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "avcosim/fmi/unit.hpp"

namespace avcosim::fmi {

// Start values are read from the registered members, so `registry` must come from a freshly
// constructed unit. Throws UnitError (checkRegistration) for an illegal registration.
std::string modelDescriptionXml(const UnitInfo& info, const Registry& registry);

// Semantic comparison of two model descriptions: every element and attribute, ScalarVariables
// matched by name and ModelStructure entries by index, numbers compared as numbers, white space
// in values collapsed, generationDateAndTime ignored. Returns one line per difference.
std::vector<std::string> compareModelDescriptions(std::string_view checkedIn, std::string_view generated);

}  // namespace avcosim::fmi
