// The modelDescription.xml of a unit, FMI 2.0 or FMI 3.0, generated from its registration: the
// unit's C++ is the single source of truth, each checked-in XML is compared with this text.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fmi/call_state.hpp"
#include "fmi/unit.hpp"

namespace avcosim::fmi {

// `registry` is exposedVariables() of a freshly constructed unit: start values are read from the
// unit's members. Throws UnitError (checkRegistration) for an illegal registration.
std::string modelDescriptionXml(const UnitInfo& info, const Registry& registry,
                                FmiVersion version = FmiVersion::fmi2);

// Semantic comparison of two model descriptions of the same version: every element and attribute,
// variables matched by name and ModelStructure entries by index (FMI 2.0) or value reference
// (FMI 3.0), numbers compared as numbers, white space in values collapsed,
// generationDateAndTime ignored. Returns one line per difference.
std::vector<std::string> compareModelDescriptions(std::string_view checkedIn, std::string_view generated);

}  // namespace avcosim::fmi
