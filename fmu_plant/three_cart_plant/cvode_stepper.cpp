#include "fmu_plant/three_cart_plant/cvode_stepper.hpp"

#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace avcosim::plant {

namespace {
// Generous: a long communication step over the fastest mode needs many internal steps, and
// running out is reported as an error rather than as a silently truncated step.
constexpr long kMaxInternalSteps = 100000;

void requireCreated(const void* object, const char* call) {
    if (!object) throw std::runtime_error(std::string(call) + " failed: out of memory or bad arguments");
}
}  // namespace

CvodeStepper::CvodeStepper(const PlantDynamics& dynamics, double relativeTolerance, double absoluteTolerance)
    : dynamics_(dynamics) {
    if (!(relativeTolerance > 0.0) || !(absoluteTolerance > 0.0) || !std::isfinite(relativeTolerance) ||
        !std::isfinite(absoluteTolerance))
        throw std::invalid_argument("CVODE tolerances must be finite and > 0, got relTol = " +
                                    std::to_string(relativeTolerance) + ", absTol = " + std::to_string(absoluteTolerance));
    const auto n = static_cast<sunindextype>(dynamics.states());
    try {
        check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
        y_ = N_VNew_Serial(n, context_);
        requireCreated(y_, "N_VNew_Serial");
        N_VConst(0.0, y_);
        cvode_ = CVodeCreate(CV_BDF, context_);
        requireCreated(cvode_, "CVodeCreate");
        check(CVodeSetErrHandlerFn(cvode_, &CvodeStepper::recordError, this), "CVodeSetErrHandlerFn");
        check(CVodeInit(cvode_, &CvodeStepper::rightHandSide, 0.0, y_), "CVodeInit");
        check(CVodeSStolerances(cvode_, relativeTolerance, absoluteTolerance), "CVodeSStolerances");
        check(CVodeSetUserData(cvode_, this), "CVodeSetUserData");
        check(CVodeSetMaxNumSteps(cvode_, kMaxInternalSteps), "CVodeSetMaxNumSteps");
        jacobian_ = SUNDenseMatrix(n, n, context_);
        requireCreated(jacobian_, "SUNDenseMatrix");
        solver_ = SUNLinSol_Dense(y_, jacobian_, context_);
        requireCreated(solver_, "SUNLinSol_Dense");
        check(CVodeSetLinearSolver(cvode_, solver_, jacobian_), "CVodeSetLinearSolver");
    } catch (...) {
        release();
        throw;
    }
}

CvodeStepper::~CvodeStepper() { release(); }

void CvodeStepper::release() {
    if (cvode_) CVodeFree(&cvode_);
    if (solver_) SUNLinSolFree(solver_);
    if (jacobian_) SUNMatDestroy(jacobian_);
    if (y_) N_VDestroy(y_);
    if (context_) SUNContext_Free(&context_);
    cvode_ = nullptr;
    solver_ = nullptr;
    jacobian_ = nullptr;
    y_ = nullptr;
    context_ = nullptr;
}

void CvodeStepper::step(double t, double h, double u, double d, std::span<double> state) {
    u_ = u;
    d_ = d;
    double* y = N_VGetArrayPointer(y_);
    std::copy(state.begin(), state.end(), y);
    check(CVodeReInit(cvode_, t, y_), "CVodeReInit");
    // Never step past the communication point: the inputs are only known up to it.
    check(CVodeSetStopTime(cvode_, t + h), "CVodeSetStopTime");
    sunrealtype reached = t;
    check(CVode(cvode_, t + h, y_, &reached, CV_NORMAL), "CVode");
    std::copy(y, y + state.size(), state.begin());
}

int CvodeStepper::rightHandSide(sunrealtype, N_Vector y, N_Vector yDot, void* self) {
    const auto& stepper = *static_cast<const CvodeStepper*>(self);
    const auto n = stepper.dynamics_.states();
    stepper.dynamics_.derivative({N_VGetArrayPointer(y), n}, stepper.u_, stepper.d_, {N_VGetArrayPointer(yDot), n});
    return 0;
}

void CvodeStepper::recordError(int, const char* module, const char* function, char* message, void* self) {
    static_cast<CvodeStepper*>(self)->lastError_ = std::string(module) + "." + function + ": " + message;
}

void CvodeStepper::check(int flag, const char* call) {
    if (flag >= 0) return;
    char* name = CVodeGetReturnFlagName(flag);
    std::string text = std::string(call) + " failed (" + (name ? name : std::to_string(flag)) + ")";
    std::free(name);
    if (!lastError_.empty()) text += ": " + lastError_;
    lastError_.clear();
    throw std::runtime_error(text);
}

}  // namespace avcosim::plant
