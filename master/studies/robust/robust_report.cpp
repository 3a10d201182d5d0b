#include "master/studies/robust/robust_report.hpp"

#include "master/studies/robust/bode_comparison.hpp"
#include "master/studies/robust/robust_cosimulation.hpp"

#include <cstdio>
#include <tuple>

namespace avcosim::master {

namespace {

std::string fixed(double v, const char* format = "%.4g") {
    char text[32];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

// Drawn now, into the report: the image, or why it could not be drawn.
void addDrawnPlot(StudyReport& report, const TimePlot& plot, const std::string& png) {
    const auto failure = drawTimePlot(plot);
    report.addParagraph(failure ? "Plot " + png + ": not drawn: " + *failure : "![" + png + "](" + png + ")");
}

}  // namespace

void describeProblem(StudyReport& report, const lti::StateSpace& P, const robust::UncertainSystem& tied,
                     const std::vector<double>& grid, const std::filesystem::path& designFolder) {
    report.addParagraph(
        "Design problem (core/robust_problem, Annex A): carts m = 1, k = 2 in [1.5, 2.5], b = 0.01 in [0.008, 0.012] "
        "for all four springs and dampers; actuator 1/(s/50+1) with Wunc = makeweight(0.4, 2, 1.5) = (1.5 s + " +
        fixed(0.4 * 2.4398) + ")/(s + 2.4398), |unc| <= 0.35; force error Wunmod = 2.1 s/(s+40), |deltaT| <= 0.4; weights "
        "Wu, WP, Wacc3, Wdist as Annex A; sensor noise 0.001 (am2) and 0.05 (am3) as two independent inputs. The design "
        "model's accelerations leave out the direct force terms, as Annex A does; the plant unit keeps them. Nominal "
        "generalized plant: " + std::to_string(P.states()) + " states (generalized_plant.json); with the uncertainty "
        "channels " + std::to_string(tied.lft().states()) + " states (uncertain_generalized_plant.json), k and b each "
        "pulled out with multiplicity 3. Frequency grid: " + std::to_string(grid.size()) + " points, 0.01-1000 rad/s "
        "plus the carts' resonances.");
    report.addParagraph(
        "The designs are the build's (avcosim-robust-design, run once to give each controller unit its resource): "
        "this study reads them and the record of how they were made (designs.json, copied here from " +
        designFolder.string() + "), so that it analyses and runs exactly the controllers the units pack. Design "
        "times are those of the build's run, which shared the machine with the rest of the build.");
}

void compareWithStudy(StudyReport& report, const nlohmann::ordered_json& metrics,
                      const robust_problem::RobustDesigns& designs) {
    const auto& h = designs.hinf.synthesis;
    // A figure of a design that may be missing (no DK controller), as text.
    const auto figure = [&](const char* key, const char* field, const char* sub = nullptr) -> std::string {
        if (!metrics.contains(key) || !metrics[key].contains(field)) return "not designed";
        const auto& v = sub ? metrics[key][field][sub] : metrics[key][field];
        return fixed(v.get<double>());
    };
    const auto text = [&](const char* key, const char* field) -> std::string {
        return metrics.contains(key) && metrics[key].contains(field) ? metrics[key][field].get<std::string>() : "not designed";
    };
    report.addParagraph(
        "Side by side with the study (ch. 4): H-infinity closed-loop peak 0.3461 (here gamma " + fixed(h.gamma) +
        ", AB13DD " + fixed(h.closedLoopNormAb13dd) + " at " + fixed(h.peakFrequency) + " rad/s), 13 states (here " +
        std::to_string(designs.hinf.controller.states()) + ": the study's 13 include the two states of Wunmod and Wunc, "
        "which the nominal plant does not reach); the study's H-infinity 'controller gain of 6.23 at 1.95 rad/s' comes "
        "from its robust performance report (here mu RP mixed " + figure("hinf", "robust_performance_mixed", "upper") + " at " +
        figure("hinf", "robust_performance_mixed", "upper_frequency") + " rad/s); complex mu 1.2538 with 35 "
        "states (here " + figure("mu_complex", "robust_performance_complex", "full_scaling_upper") + " with k and b as "
        "repeated complex scalars, the objective of its DK iteration (dk_log.csv: each D-step fits AB13MD's diagonal D, "
        "then a full D on k's and b's blocks chosen to minimise the scaled peak; its lower bound is the mixed one, " +
        figure("mu_complex", "mu_lower") + ", a real perturbation), and " +
        figure("mu_complex", "robust_performance_complex", "upper") + " with them as independent complex scalars, with " +
        figure("mu_complex", "order") + " states; MATLAB's dksyn uses other grids and fits); "
        "mixed mu 0.8271 with 87 states (here " + figure("mu_mixed", "mu_upper") +
        ", " + figure("mu_mixed", "robust_performance_mixed", "full_scaling_upper") + " with full D and G on the repeated k "
        "and b, with " + figure("mu_mixed", "order") + " states, by D-G-K iteration (dk_log_mixed.csv): each K-step scales "
        "the plant by a fitted D, normalises it by the last mixed peak and realises a smooth fitted G on each real "
        "channel by the two-port of its J-spectral factor, so that the H-infinity norm bounds mixed mu; MATLAB's dksyn "
        "uses other grids and fits); reduced order 8 "
        "with 0.9796 (here order " + figure("reduced", "order") + " with " + figure("reduced", "mu_upper") + ", full D-G " +
        figure("reduced", "robust_performance_mixed", "full_scaling_upper") + "; " +
        text("reduced", "choice") + ")." + (designs.find("mu_mixed") ? "" : " D-G-K iteration failed: " +
        text("mu_mixed", "dk_failure") + "; the study reduced the H-infinity controller instead.") + " The study fed both noise weights "
        "from one input; that plant has a rank-1 D21 and needs regularisation (1e-3): gamma " +
        fixed(metrics["hinf_shared_noise"]["gamma"]) + ".");
    report.addParagraph(
        "Two upper bounds of mu: AB13MD takes real blocks of size 1 only, so each of k and b, which enter three times, "
        "is bounded as three independent scalars with diagonal D and G scalings; 'full-D-G' is the bound with a full "
        "Hermitian 3x3 D and G on each (core/robust/full_scaling_bound: bisection on the level, one DSDP semidefinite "
        "program per level, each accepted level rechecked by an eigenvalue decomposition of the LMI), taken where the "
        "AB13MD bound could hold the peak. For the complex problem the same with G = 0 bounds k and b as repeated complex "
        "scalars, a smaller set than the independent complex scalars of AB13MD's complex column. The table's 'upper' columns and the DK iterations use AB13MD's bound, except the complex DK iteration on Annex A's model, which stops on the repeated-scalar bound; the reduced orders are chosen by the full-scaling one.");
    report.addParagraph(
        "Beyond the study: the same problem with the accelerations as the plant unit measures them (the actuator "
        "force on cart 3 reaches am3), each design analysed on that model. Complex mu (DK, dk_log_force_terms.csv): "
        "robust performance mu complex " + figure("mu_force_terms", "robust_performance_complex", "upper") + ", mixed " +
        figure("mu_force_terms", "robust_performance_mixed", "upper") + ", " + figure("mu_force_terms", "order") +
        " states. Mixed mu (dk_log_mixed_force_terms.csv; D-G-K progressed slowly on this model, so this is a DK "
        "iteration on complex D whose K-steps are also weighted by a fit of mixed mu / complex mu over frequency, a "
        "mu-K weighting, not D-G-K): mixed " +
        figure("mu_mixed_force_terms", "mu_upper") + " / " + figure("mu_mixed_force_terms", "mu_lower") + ", " +
        figure("mu_mixed_force_terms", "order") + " states, robust stability mixed " +
        figure("mu_mixed_force_terms", "robust_stability_mixed", "upper") + "; its truncation to order " +
        figure("reduced_force_terms", "order") + " keeps mixed mu " + figure("reduced_force_terms", "mu_upper") + " (" +
        text("reduced_force_terms", "choice") + "; reduction_curve_force_terms.csv holds the orders up to it). "
        "These are the designs that run on the plant unit.");
}

void describeCosimulation(StudyReport& report, const std::vector<std::string>& realisationNotes) {
    report.addParagraph(
        "Co-simulation: DisturbanceSource (unit white noise per step through Wdist = 0.25/(s+0.25), seed 1), "
        "ThreeCartPlant (structure robust_study, exact ZOH map, no sensor noise, as the study's lsim), the controller "
        "unit (H-infinity: HinfController.fmu with its packed design; the others: LtiController.fmu reading the JSON "
        "written here), Jacobi, h = 0.01 s, 100 s; RMS over [10, 100] s. Jacobi adds one step (0.01 s) of delay around "
        "the loop in every run. Worst case: core/robust's worst-case gain of the (k, b, deltaT, unc) closed loop and "
        "its perturbation, realised as plant parameters:\n" + [&] {
            std::string notes;
            for (const auto& n : realisationNotes) notes += n + "\n";
            return notes;
        }());
}

void addRobustPlots(StudyReport& report, const plant::Structure& structure,
                    const robust_problem::RobustDesigns& designs, const std::filesystem::path& folder,
                    const std::set<std::string>& divergedRuns) {
    for (const auto& plot : writeBodeComparison(structure, designs.controllers, folder))
        report.addParagraph(plot.find("not drawn") == std::string::npos ? "![" + plot + "](" + plot + ")" : "Plot " + plot);
    TimePlot curvePlot{.png = folder / "reduction_curve.png",
                       .title = "mixed mu (robust performance) vs order of the truncation",
                       .yLabel = "mu",
                       .series = {},
                       .xLabel = "controller order"};
    for (const auto& reduction : designs.reductions)
        for (const auto& [column, bound] : {std::pair{"mu_mixed_upper", "AB13MD"}, {"mu_mixed_full_scalings", "full D-G"}})
            curvePlot.series.push_back({folder / reduction.curveFile, column, reduction.of + ", " + bound});
    addDrawnPlot(report, curvePlot, "reduction_curve.png");
    for (const auto& c : designs.controllers) {
        const auto png = "mu_" + c.key + ".png";
        TimePlot plot{.png = folder / png, .title = "mu over frequency, " + c.title, .yLabel = "mu", .series = {},
                      .xLabel = "frequency [rad/s]", .logX = true};
        for (const auto& [column, legend] : {std::pair{"rp_mixed_upper", "RP mixed upper"},
                                             {"rp_mixed_lower", "RP mixed lower"},
                                             {"rp_complex_upper", "RP complex upper"},
                                             {"rs_mixed_upper", "RS mixed upper"},
                                             {"rs_springs8_upper", "RS 8 springs upper"}})
            plot.series.push_back({folder / ("mu_" + c.key + ".csv"), column, legend});
        addDrawnPlot(report, plot, png);
    }
    for (const auto& [column, unit, label] : {std::tuple{kRobustX2, "x2 [m]", "x2"}, std::tuple{kRobustForce, "fs [N]", "fs"}})
        for (const char* plantCase : {"nominal", "worst"}) {
            TimePlot plot{std::string(label) + "_" + plantCase + ".png",
                          std::string(label) + ", " + plantCase + " plant", unit, {}, 0.0, kRobustStopTime};
            if (std::string(plantCase) == "nominal") plot.series.push_back({"open_loop.csv", column, "open loop"});
            for (const auto& c : designs.controllers)
                if (!divergedRuns.contains(c.key + "_" + plantCase + ".csv"))
                    plot.series.push_back({c.key + "_" + plantCase + ".csv", column, c.title});
            report.addPlot(plot);
        }
}

}  // namespace avcosim::master
