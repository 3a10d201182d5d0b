// Saving and restoring the internal state of the adaptive filters for fmi2Get/SetFMUstate:
// weights, every delay line (storage and position), RLS's covariance root or the fast RLS's
// predictors, gain and energies, the sliding transforms and bin powers of the transform-domain
// form, and the excitation generator. Each load resets the filter first (a running filter,
// whatever it went through since), reads back exactly what the matching save wrote, and throws
// fmi::UnitError when the saved sizes do not fit the filter (a state of another configuration or
// damaged bytes).
#pragma once

#include "core/adaptive/feedback_fxlms.hpp"
#include "core/adaptive/feedback_transform_domain_fxlms.hpp"
#include "core/adaptive/fxlms.hpp"
#include "core/adaptive/nlms.hpp"
#include "core/adaptive/rls_feedforward.hpp"
#include "core/adaptive/transform_domain_fxlms.hpp"
#include "fmi/unit.hpp"

#include <optional>
#include <random>

namespace avcosim::controllers {

void saveFilter(fmi::StateWriter& out, const adaptive::Nlms& filter);
void loadFilter(fmi::StateReader& in, adaptive::Nlms& filter);
void saveFilter(fmi::StateWriter& out, const adaptive::FxLms& filter);
void loadFilter(fmi::StateReader& in, adaptive::FxLms& filter);
void saveFilter(fmi::StateWriter& out, const adaptive::FeedbackFxLms& filter);
void loadFilter(fmi::StateReader& in, adaptive::FeedbackFxLms& filter);
void saveFilter(fmi::StateWriter& out, const adaptive::TransformDomainFxLms& filter);
void loadFilter(fmi::StateReader& in, adaptive::TransformDomainFxLms& filter);
void saveFilter(fmi::StateWriter& out, const adaptive::FeedbackTransformDomainFxLms& filter);
void loadFilter(fmi::StateReader& in, adaptive::FeedbackTransformDomainFxLms& filter);
void saveFilter(fmi::StateWriter& out, const adaptive::RlsFeedforward& filter);
void loadFilter(fmi::StateReader& in, adaptive::RlsFeedforward& filter);

// A unit that holds its filter in one of two forms (plain or transform-domain): the engaged one.
template <class Plain, class TransformDomain>
void saveEngaged(fmi::StateWriter& out, const std::optional<Plain>& plain,
                 const std::optional<TransformDomain>& transformDomain) {
    if (transformDomain) saveFilter(out, *transformDomain);
    else saveFilter(out, *plain);
}
template <class Plain, class TransformDomain>
void loadEngaged(fmi::StateReader& in, std::optional<Plain>& plain, std::optional<TransformDomain>& transformDomain) {
    if (transformDomain) loadFilter(in, *transformDomain);
    else loadFilter(in, *plain);
}

// The generator and the distribution (which may hold a second normal value in reserve); the load
// refuses a distribution other than `noise`'s (UnitError).
void saveRandom(fmi::StateWriter& out, const std::mt19937& generator, const std::normal_distribution<double>& noise);
void loadRandom(fmi::StateReader& in, std::mt19937& generator, std::normal_distribution<double>& noise);

}  // namespace avcosim::controllers
