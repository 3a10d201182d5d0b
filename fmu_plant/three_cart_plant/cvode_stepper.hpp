// SUNDIALS CVODE (BDF, dense direct linear solver) integrating the plant's general, possibly
// nonlinear, equations. Re-initialised at every step: the inputs jump at communication points,
// and restarting there is what keeps the integration accurate across the jumps.
#pragma once

#include "core/plant/plant_dynamics.hpp"
#include "fmu_plant/three_cart_plant/plant_stepper.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <string>

namespace avcosim::plant {

class CvodeStepper final : public PlantStepper {
public:
    // Keeps a reference to dynamics (it must outlive the stepper). Throws std::runtime_error
    // naming the CVODE call that failed, or std::invalid_argument for tolerances that are not > 0.
    CvodeStepper(const PlantDynamics& dynamics, double relativeTolerance, double absoluteTolerance);
    ~CvodeStepper() override;
    CvodeStepper(const CvodeStepper&) = delete;
    CvodeStepper& operator=(const CvodeStepper&) = delete;

    void step(double t, double h, double u, double d, std::span<double> state) override;

private:
    static int rightHandSide(sunrealtype t, N_Vector y, N_Vector yDot, void* self);
    static void recordError(int code, const char* module, const char* function, char* message, void* self);
    // Throws std::runtime_error "<call> failed (<flag name>): <CVODE's message>" for flag < 0.
    void check(int flag, const char* call);
    void release();

    const PlantDynamics& dynamics_;
    double u_ = 0.0;
    double d_ = 0.0;
    std::string lastError_;
    SUNContext context_ = nullptr;
    N_Vector y_ = nullptr;
    SUNMatrix jacobian_ = nullptr;
    SUNLinearSolver solver_ = nullptr;
    void* cvode_ = nullptr;
};

}  // namespace avcosim::plant
