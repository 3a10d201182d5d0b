// avcosim-robust-design: designs one of the robust study's controllers on the structure given and
// writes it in the LtiController format (inputs am2, am3; output u). Run at build time to give each
// controller unit its default resource; FMI-free.
#include "lti/state_space_json.hpp"
#include "model/structure_loader.hpp"
#include "robust_problem/generalized_plant.hpp"
#include "robust_problem/hinf_design.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    using namespace avcosim;
    CLI::App app{"Designs a controller of the robust study and writes it as state-space JSON"};
    std::string structureFile, design = "hinf", output;
    app.add_option("--structure", structureFile, "URDF structure of the plant (robust_study.urdf)")->required();
    app.add_option("--design", design, "which design")->check(CLI::IsMember({"hinf"}));
    app.add_option("--output", output, "JSON file to write")->required();
    CLI11_PARSE(app, argc, argv);
    try {
        const lti::StateSpace P = robust_problem::generalizedPlant(plant::loadStructure(structureFile));
        const robust_problem::HinfDesign hinf = robust_problem::designHinf(P);
        lti::writeStateSpaceJson(hinf.controller, output);
        std::printf("%s: gamma %.6g (closed loop %.6g by AB13DD), %ld states, %.3f s -> %s\n", design.c_str(),
                    hinf.synthesis.gamma, hinf.synthesis.closedLoopNormAb13dd,
                    static_cast<long>(hinf.controller.states()), hinf.seconds, output.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "avcosim-robust-design: %s\n", e.what());
        return 1;
    }
    return 0;
}
