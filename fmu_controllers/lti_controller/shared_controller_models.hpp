// Controller models and their step maps, shared by every instance of the unit in one process.
// A large controller (about 100 states) costs milliseconds to read from its JSON file and as
// much again to discretise; an importer that instantiates it many times (a Monte-Carlo run, a
// test suite) would pay that for each instance. A model is known by its file's content, so an
// edited file is read again. Thread-safe: an importer may instantiate from several threads.
#pragma once

#include "core/lti/held_input_stepper.hpp"

#include <filesystem>
#include <memory>

namespace avcosim::units {

// The model in the state-space JSON file; throws what lti::readStateSpaceJson throws.
std::shared_ptr<const lti::StateSpace> sharedControllerModel(const std::filesystem::path& file);

// The exact map of step h for a model from sharedControllerModel; throws what lti::heldInputMap
// throws.
std::shared_ptr<const lti::HeldInputMap> sharedStepMap(const std::shared_ptr<const lti::StateSpace>& model, double h);

}  // namespace avcosim::units
