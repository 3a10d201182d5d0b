// The generalized plant of Annex A built from named blocks: its size and signals, every channel
// against the product of the blocks' own frequency responses, the uncertainty channels, and the
// real parameters pulled out as an LFT.
#include "core/lti/frequency_response.hpp"
#include "core/lti/interconnect.hpp"
#include "core/plant/linear_models.hpp"
#include "core/robust_problem/cart_model.hpp"
#include "core/robust_problem/first_order_weight.hpp"
#include "core/robust_problem/generalized_plant.hpp"
#include "core/robust_problem/study_weights.hpp"
#include "core/robust_problem/uncertain_plant.hpp"
#include "tests/robust_study/study_structure.hpp"

#include <gtest/gtest.h>

#include <complex>

namespace avcosim::robust_problem {
namespace {

using testing::robustStudyStructure;
using Strings = std::vector<std::string>;

std::complex<double> at(const lti::StateSpace& siso, double w) { return lti::freqResponse(siso, w)(0, 0); }

Eigen::Index column(const lti::StateSpace& s, const std::string& name) {
    return std::find(s.inputs.begin(), s.inputs.end(), name) - s.inputs.begin();
}
Eigen::Index row(const lti::StateSpace& s, const std::string& name) {
    return std::find(s.outputs.begin(), s.outputs.end(), name) - s.outputs.begin();
}

TEST(FirstOrderWeight, HasTheThreeMagnitudesOfMakeweight) {
    const lti::StateSpace w = actuatorUncertaintyWeight("u", "z");
    EXPECT_NEAR(std::abs(at(w, 0.0)), 0.4, 1e-12);
    EXPECT_NEAR(std::abs(at(w, 2.0)), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(at(w, 1e9)), 1.5, 1e-8);
    EXPECT_NEAR(firstOrderWeightPole(0.4, 2.0, 1.5), 2.0 * std::sqrt(1.25 / 0.84), 1e-12);
    EXPECT_THROW(firstOrderWeight(0.4, 2.0, 0.9), std::invalid_argument);  // never crosses 1
    EXPECT_THROW(firstOrderWeight(0.4, 0.0, 1.5), std::invalid_argument);
}

TEST(CartModel, IsTheMechanicalModelWithoutDirectForceTerms) {
    const lti::StateSpace carts = studyCartModel(robustStudyStructure());
    const lti::StateSpace mech = plant::mechanicalModel(robustStudyStructure());
    EXPECT_EQ(carts.outputs, (Strings{"xm2", "am2", "am3"}));
    EXPECT_TRUE(carts.D.isZero());
    EXPECT_EQ(carts.A, mech.A);
    // a3 of the physical model = the study's am3 + fs / m3 (force on cart 3).
    for (const double w : {0.5, 2.0, 9.0}) {
        const Eigen::MatrixXcd study = lti::freqResponse(carts, w), physical = lti::freqResponse(mech, w);
        EXPECT_LT(std::abs(physical(row(mech, "a3"), 0) - study(2, 0) - 1.0), 1e-12);
        EXPECT_LT(std::abs(physical(row(mech, "a2"), 1) - study(1, 1)), 1e-12);
    }
}

TEST(CartModel, WithForceTermsIsThePhysicalModelsAccelerations) {
    const lti::StateSpace carts = studyCartModel(robustStudyStructure(), AccelerationModel::WithForceTerms);
    const lti::StateSpace mech = plant::mechanicalModel(robustStudyStructure());
    for (const double w : {0.0, 0.5, 2.0, 9.0, 300.0}) {
        const Eigen::MatrixXcd model = lti::freqResponse(carts, w), physical = lti::freqResponse(mech, w);
        for (Eigen::Index input = 0; input < 2; ++input) {
            EXPECT_LT(std::abs(physical(row(mech, "a2"), input) - model(1, input)), 1e-12) << "omega " << w;
            EXPECT_LT(std::abs(physical(row(mech, "a3"), input) - model(2, input)), 1e-12) << "omega " << w;
            EXPECT_LT(std::abs(physical(row(mech, "x2"), input) - model(0, input)), 1e-12) << "omega " << w;
        }
    }
}

TEST(GeneralizedPlant, HasElevenStatesAndTheStudysSignals) {
    const lti::StateSpace P = generalizedPlant(robustStudyStructure());
    EXPECT_EQ(P.states(), 11);
    EXPECT_EQ(P.inputs, (Strings{"dist", "noise1", "noise2", "u"}));
    EXPECT_EQ(P.outputs, (Strings{"e1", "e2", "e3", "m1", "m2"}));
    // D12 = Wu(inf) = 15 on e1; D21 = diag(0.001, 0.05): the rank conditions of H-infinity hold.
    EXPECT_NEAR(P.D(0, 3), 15.0, 1e-12);
    EXPECT_NEAR(P.D(3, 1), kNoiseGainAm2, 1e-15);
    EXPECT_NEAR(P.D(4, 2), kNoiseGainAm3, 1e-15);
    EXPECT_EQ(P.D(3, 2), 0.0);
    EXPECT_EQ(P.D(4, 1), 0.0);
}

TEST(GeneralizedPlant, EveryChannelIsTheProductOfItsBlocks) {
    const lti::StateSpace P = generalizedPlant(robustStudyStructure());
    const lti::StateSpace carts = studyCartModel(robustStudyStructure());
    const lti::StateSpace act = nominalActuator(), wp = performanceWeight(), wacc3 = accelerationWeight(),
                          wu = controlWeight(), wdist = disturbanceColouring();
    for (const double w : {0.05, 0.3, 1.4, 2.6, 7.0, 60.0}) {
        const Eigen::MatrixXcd G = lti::freqResponse(P, w);
        const Eigen::MatrixXcd C = lti::freqResponse(carts, w);  // rows xm2, am2, am3; columns fs, ds
        const double tol = 1e-11 * (1.0 + G.norm());
        const auto expect = [&](const char* out, const char* in, std::complex<double> value) {
            EXPECT_LT(std::abs(G(row(P, out), column(P, in)) - value), tol) << in << " -> " << out << " at " << w;
        };
        expect("e1", "u", at(wu, w));
        expect("e1", "dist", 0.0);
        expect("e2", "dist", at(wp, w) * C(1, 1) * at(wdist, w));
        expect("e3", "dist", at(wacc3, w) * C(2, 1) * at(wdist, w));
        expect("e2", "u", at(wp, w) * C(1, 0) * at(act, w));
        expect("e3", "u", at(wacc3, w) * C(2, 0) * at(act, w));
        expect("m1", "dist", C(1, 1) * at(wdist, w));
        expect("m2", "u", C(2, 0) * at(act, w));
        expect("m1", "noise1", kNoiseGainAm2);
        expect("m2", "noise2", kNoiseGainAm3);
        expect("m1", "noise2", 0.0);
        expect("e2", "noise1", 0.0);
    }
}

TEST(GeneralizedPlant, SharedNoiseMakesD21RankDeficient) {
    const lti::StateSpace P = generalizedPlant(robustStudyStructure(), {SensorNoise::Shared, false});
    EXPECT_EQ(P.inputs, (Strings{"dist", "noise", "u"}));
    const Eigen::MatrixXd D21 = P.D.block(3, 0, 2, 2);
    EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(D21).rank(), 1);
}

TEST(GeneralizedPlant, UncertaintyChannelsCarryTheWeightsAndVanishAtZero) {
    const lti::StateSpace U = generalizedPlant(robustStudyStructure(), {SensorNoise::Independent, true});
    const lti::StateSpace P = generalizedPlant(robustStudyStructure());
    EXPECT_EQ(U.states(), 13);
    EXPECT_EQ(U.inputs, (Strings{"wT", "wunc", "dist", "noise1", "noise2", "u"}));
    EXPECT_EQ(U.outputs, (Strings{"zT", "zunc", "e1", "e2", "e3", "m1", "m2"}));
    const lti::StateSpace nominalPart = lti::selectSignals(U, P.outputs, P.inputs);
    const lti::StateSpace act = nominalActuator();
    for (const double w : {0.2, 2.0, 30.0}) {
        EXPECT_LT((lti::freqResponse(nominalPart, w) - lti::freqResponse(P, w)).norm(), 1e-10);
        const Eigen::MatrixXcd G = lti::freqResponse(U, w);
        const auto wunmod = at(unmodelledDynamicsWeight("a", "b"), w);
        const auto wunc = at(actuatorUncertaintyWeight("a", "b"), w);
        EXPECT_LT(std::abs(G(row(U, "zT"), column(U, "u")) - wunmod * at(act, w)), 1e-10);
        EXPECT_LT(std::abs(G(row(U, "zunc"), column(U, "u")) - wunc), 1e-10);
        EXPECT_LT(std::abs(G(row(U, "zT"), column(U, "wunc")) - wunmod * at(act, w)), 1e-10);
        // The force error wT enters where fs does, after the actuator.
        EXPECT_LT(std::abs(G(row(U, "m2"), column(U, "wT")) * at(act, w) - G(row(U, "m2"), column(U, "u"))), 1e-10);
    }
}

std::vector<int> blockSizes(const robust::UncertainSystem& U) {
    std::vector<int> sizes;
    for (const auto& e : U.elements()) sizes.push_back(e.size);
    return sizes;
}

TEST(UncertainPlant, PullsKAndBOutWithMultiplicityThree) {
    const robust::UncertainSystem U = uncertainGeneralizedPlant(robustStudyStructure(), studyParameters());
    ASSERT_EQ(U.elements().size(), 4u);
    // k multiplies the 3x3 stiffness pattern of rank 3 (four springs on three carts); b likewise.
    EXPECT_EQ(blockSizes(U), (std::vector<int>{3, 3, 1, 1}));
    EXPECT_EQ(U.elements()[0].name, "k");
    EXPECT_EQ(U.elements()[0].kind, robust::UncertaintyKind::RealParameter);
    EXPECT_EQ(U.elements()[2].name, kDelayElement);
    EXPECT_EQ(U.elements()[2].bound, kDelayUncertaintyBound);
    EXPECT_EQ(U.elements()[3].bound, kActuatorUncertaintyBound);
    EXPECT_EQ(U.deltaChannels(), 8);
    EXPECT_EQ(U.lft().states(), 13);
    EXPECT_EQ(U.nominal().states(), 13);
}

TEST(UncertainPlant, IndependentSpringsAreEightScalarParameters) {
    const robust::UncertainSystem U =
        uncertainGeneralizedPlant(robustStudyStructure(), independentSpringParameters(robustStudyStructure()));
    EXPECT_EQ(blockSizes(U), (std::vector<int>{1, 1, 1, 1, 1, 1, 1, 1, 1, 1}));
    EXPECT_EQ(U.elements()[7].name, "b4");
}

// The plant built directly: structure at the values, dynamic channels closed by static gains.
lti::StateSpace builtDirectly(const std::vector<RealParameter>& parameters, const std::vector<double>& values,
                              double deltaT, double unc) {
    plant::Structure s = robustStudyStructure();
    for (std::size_t i = 0; i < parameters.size(); ++i) parameters[i].apply(s, values[i]);
    const GeneralizedPlantOptions channels{SensorNoise::Independent, true};
    return lti::connect({generalizedPlant(s, channels),
                         lti::staticGain(Eigen::MatrixXd::Constant(1, 1, deltaT), {"zT"}, {"wT"}),
                         lti::staticGain(Eigen::MatrixXd::Constant(1, 1, unc), {"zunc"}, {"wunc"})},
                        generalizedPlantInputs({}), generalizedPlantOutputs({}));
}

TEST(UncertainPlant, SubstitutionGivesThePlantBuiltAtThoseValues) {
    for (const auto& parameters : {studyParameters(), independentSpringParameters(robustStudyStructure())}) {
        const robust::UncertainSystem U = uncertainGeneralizedPlant(robustStudyStructure(), parameters);
        std::vector<double> values;
        for (std::size_t i = 0; i < parameters.size(); ++i)
            values.push_back(i % 2 ? parameters[i].lower + 0.1 * (i + 1) * (parameters[i].upper - parameters[i].lower) / 9
                                   : parameters[i].upper);
        const double dT = -0.3, dUnc = 0.2;
        const lti::StateSpace substituted =
            U.substitute(perturbationValues(parameters, values, lti::staticGain(Eigen::MatrixXd::Constant(1, 1, dT)),
                                            lti::staticGain(Eigen::MatrixXd::Constant(1, 1, dUnc))));
        const lti::StateSpace direct = builtDirectly(parameters, values, dT, dUnc);
        for (const double w : {0.3, 1.7, 3.1}) {
            const Eigen::MatrixXcd expected = lti::freqResponse(direct, w);
            EXPECT_LT((lti::freqResponse(substituted, w) - expected).norm(), 1e-9 * (1.0 + expected.norm())) << w;
        }
    }
}

}  // namespace
}  // namespace avcosim::robust_problem
