// Linear time-invariant system in state-space form with named inputs and outputs.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace avcosim::lti {

struct StateSpace {
    Eigen::MatrixXd A, B, C, D;
    std::vector<std::string> inputs;   // one name per column of B and D (or none: unnamed)
    std::vector<std::string> outputs;  // one name per row of C and D (or none: unnamed)
    double sampleTime = 0.0;           // 0: continuous time; > 0: discrete with this period

    Eigen::Index states() const { return A.rows(); }
    Eigen::Index inputCount() const { return B.cols(); }
    Eigen::Index outputCount() const { return C.rows(); }
    bool isDiscrete() const { return sampleTime > 0.0; }
    // A static system (no states) has the same meaning in continuous and discrete time.
    bool isStatic() const { return A.rows() == 0; }
    // Throws std::invalid_argument naming the first inconsistent dimension.
    void validate() const;
};

// y = K u, no states; names optional (empty: unnamed).
StateSpace staticGain(const Eigen::MatrixXd& K, std::vector<std::string> inputs = {},
                      std::vector<std::string> outputs = {});

// Exact zero-order-hold discretisation over period h (matrix exponential of the augmented
// matrix [A B; 0 0] * h): exact for inputs held constant over each period.
StateSpace discretizeZoh(const StateSpace& continuous, double h);

}  // namespace avcosim::lti
