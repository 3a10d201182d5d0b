#include "core/robust_problem/real_parameter.hpp"

namespace avcosim::robust_problem {

namespace {

constexpr double kStiffness = 2.0, kStiffnessLow = 1.5, kStiffnessHigh = 2.5;
constexpr double kDamping = 0.01, kDampingLow = 0.008, kDampingHigh = 0.012;

}  // namespace

std::vector<RealParameter> studyParameters() {
    return {
        {"k", kStiffness, kStiffnessLow, kStiffnessHigh,
         [](plant::Structure& s, double v) {
             for (auto& spring : s.springs) spring.stiffness = v;
         }},
        {"b", kDamping, kDampingLow, kDampingHigh,
         [](plant::Structure& s, double v) {
             for (auto& spring : s.springs) spring.damping = v;
         }},
    };
}

std::vector<RealParameter> independentSpringParameters(const plant::Structure& structure) {
    std::vector<RealParameter> parameters;
    const std::size_t n = structure.springs.size();
    for (std::size_t i = 0; i < n; ++i)
        parameters.push_back({"k" + std::to_string(i + 1), kStiffness, kStiffnessLow, kStiffnessHigh,
                              [i](plant::Structure& s, double v) { s.springs.at(i).stiffness = v; }});
    for (std::size_t i = 0; i < n; ++i)
        parameters.push_back({"b" + std::to_string(i + 1), kDamping, kDampingLow, kDampingHigh,
                              [i](plant::Structure& s, double v) { s.springs.at(i).damping = v; }});
    return parameters;
}

}  // namespace avcosim::robust_problem
