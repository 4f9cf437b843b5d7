// Open-loop experiments on the plant (scenario kind "open_loop"): the composition loops
// in manual, so L and V stay at their design values (plus the experiment), D and B
// follow the levels (P-controllers or ideal), the feed carries the scenario's
// disturbances. Each experiment moves one input by a step, a pulse or a PRBS and records
// the responses. The identification finds, at the design point,
//  * the steady-state gains of (Xd, Xw) of every column to (L, V) of every column by small
//    steps of both signs (each stepped plant settled to its own steady state), and
//  * the linearised model dx/dt = A x + B u, y = C x from a numerical Jacobian of the same
//    right-hand side: its gains −C A⁻¹ B and eigenvalues, the slowest time constant
//    −1/max Re λ; the decay rate of the step response's tail checks that time constant.
#pragma once

#include "column/design.h"
#include "column/study.h"
#include "common/output.h"
#include "common/progress.h"

#include <Eigen/Dense>

#include <complex>
#include <string>
#include <vector>

namespace verstak::column {

struct ExperimentResponse
{
    std::string label;                     ///< "L step +0.5 kmol/h, column 1"
    std::string input;                     ///< "L1", "V1", "F", "x_light" …
    std::vector<double> t_s;
    std::vector<double> value;             ///< the moved input, absolute (kmol/h or mol/mol)
    /// Per column: light key in distillate and bottoms (true), levels %, D, B kmol/h.
    std::vector<std::vector<double>> xd, xw, drumLevel, reboilerLevel, distillate, bottoms;
};

struct IdentificationResult
{
    std::vector<std::string> inputs;       ///< "L1", "V1", "L2", …
    std::vector<std::string> outputs;      ///< "Xd1", "Xw1", …
    std::vector<double> steps;             ///< ± step of each input, kmol/h
    Eigen::MatrixXd gainStep;              ///< outputs × inputs, (mol/mol)/(kmol/h)
    Eigen::MatrixXd gainLinear;
    double conditionStep = 0.0, conditionLinear = 0.0;
    double rgaStep11 = 0.0;                ///< λ₁₁ of the first column's 2 × 2 block
    std::vector<std::complex<double>> eigenvalues; ///< 1/s, slowest first
    double slowestTimeConstant_s = 0.0;    ///< −1/max Re λ
    double tailTimeConstant_s = 0.0;       ///< from the tail of the +L step response of column 1's Xw
};

struct OpenLoopResult
{
    DesignPoint design;
    std::vector<ExperimentResponse> responses;
    bool identified = false;
    IdentificationResult identification;
    double simulated_s = 0.0, wall_s = 0.0; ///< the experiments' simulated and wall time
};

/// Experiments and identification; progress 0…1. Throws Cancelled, NumericError.
OpenLoopResult runOpenLoop(const Study& study, Progress& progress);
RunOutput makeOpenLoopOutput(const Study& study, const OpenLoopResult& result);

} // namespace verstak::column
