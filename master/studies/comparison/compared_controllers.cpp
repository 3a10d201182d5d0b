#include "master/studies/comparison/compared_controllers.hpp"

#include "master/studies/common/fmu_locator.hpp"
#include "master/studies/common/unit_settings.hpp"

#include <algorithm>
#include <stdexcept>

namespace avcosim::master::comparison {

namespace {

SsdComponent controllerComponent(const std::string& modelIdentifier, std::vector<SsdParameter> parameters,
                                 const std::vector<std::pair<std::string, std::string>>& measurements,
                                 const std::string& output) {
    using C = ConnectorKind;
    std::vector<SsdConnector> connectors{{output, C::Output, SsdType::Real}};
    for (const auto& [from, to] : measurements) connectors.push_back({to, C::Input, SsdType::Real});
    return {"controller", packedFmu(modelIdentifier).string(), std::move(connectors), std::move(parameters)};
}

}  // namespace

ComparedController robustController(const std::string& controllerFile, double enableTime) {
    const std::vector<std::pair<std::string, std::string>> measurements{{"am1", "y1"}, {"am2", "y2"}};
    return {"robust",
            "H-infinity (LtiController)",
            controllerComponent("LtiController",
                                parameterBindings(LtiControllerSettings{.controllerFile = controllerFile,
                                                                        .enableTime = enableTime}),
                                measurements, "u1"),
            measurements,
            "u1"};
}

const ControlCase& rlsCase() {
    static const ControlCase rls = [] {
        const auto cases = controlCases(0);
        const auto it = std::find_if(cases.begin(), cases.end(), [](const auto& c) { return c.key == "rls"; });
        if (it == cases.end()) throw std::logic_error("the control cases have no case 'rls'");
        return *it;
    }();
    return rls;
}

ComparedController adaptiveController(const std::string& secondaryFile, const std::string& couplingFile,
                                      double enableTime) {
    const ControllerUnit unit = controllerUnit(rlsCase(), secondaryFile, couplingFile, enableTime);
    const std::vector<std::pair<std::string, std::string>> measurements{{"am1", "x"}, {"am2", "e"}};
    return {"adaptive",
            "RLS feedforward with coupling compensation (RlsFeedforwardController)",
            controllerComponent(unit.modelIdentifier, unit.parameters, measurements, "u"),
            measurements,
            "u"};
}

}  // namespace avcosim::master::comparison
