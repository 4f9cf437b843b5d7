// The open-loop run's result.json, figures and tables.
#include "column/openloop.h"

#include "column/run.h"

#include <cmath>

namespace verstak::column {
namespace {

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2",
                                "#7f7f7f", "#bcbd22"};

Json matrixJson(const Eigen::MatrixXd& m)
{
    Json rows = Json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        Json row = Json::array();
        for (Eigen::Index j = 0; j < m.cols(); ++j)
            row.push_back(m(i, j));
        rows.push_back(row);
    }
    return rows;
}

Figure responseFigure(const ExperimentResponse& r, std::size_t k, const Study& study)
{
    Figure f;
    f.id = "response_" + std::to_string(k + 1);
    f.title = "Open loop, " + r.label + ": light key in distillate (solid) and bottoms (dashed), change";
    f.xLabel = "time, min";
    f.yLabel = "Δx, mol/mol";
    for (std::size_t c = 0; c < r.xd.size(); ++c) {
        const std::string lk = study.components[c].name;
        for (int which = 0; which < 2; ++which) {
            const auto& series = which == 0 ? r.xd[c] : r.xw[c];
            Series s;
            s.name = (which == 0 ? "Xd" : "Xw") + std::to_string(c + 1) + " (" + lk + ")";
            s.color = kColours[c % 9];
            s.dashed = which == 1;
            for (std::size_t i = 0; i < r.t_s.size(); ++i) {
                s.x.push_back(r.t_s[i] / 60.0);
                s.y.push_back(series[i] - series.front());
            }
            f.series.push_back(std::move(s));
        }
    }
    return f;
}

Figure inputFigure(const ExperimentResponse& r, std::size_t k)
{
    Figure f;
    f.id = "input_" + std::to_string(k + 1);
    f.title = "Open loop, " + r.label + ": the input";
    f.xLabel = "time, min";
    f.yLabel = r.input + (r.input.rfind("x_", 0) == 0 || r.input == "z_F" ? ", mol/mol" : ", kmol/h");
    Series s;
    s.name = r.input;
    s.color = "#333333";
    for (std::size_t i = 0; i < r.t_s.size(); ++i) {
        s.x.push_back(r.t_s[i] / 60.0);
        s.y.push_back(r.value[i]);
    }
    f.series.push_back(std::move(s));
    return f;
}

} // namespace

RunOutput makeOpenLoopOutput(const Study& study, const OpenLoopResult& r)
{
    RunOutput out;
    out.title = "Column (open loop): " + study.name;
    out.parameters = {{"study", study.name},
                      {"experiment duration", formatNumber(study.scenario.duration_s / 60.0, 5) + " min"},
                      {"feed", feedText(study)},
                      {"VLE", study.vle == VleModel::Raoult ? "Raoult (vapour-pressure correlations)"
                                                            : "constant relative volatility"},
                      {"experiments", std::to_string(study.experiments.size())}};
    Json design = Json::array();
    Table designTable;
    designTable.id = "design";
    designTable.title = "Design steady state (open loop start)";
    designTable.columns = {"column", "stages", "feed stage", "F, kmol/h", "D, kmol/h", "L, kmol/h", "V, kmol/h",
                           "B, kmol/h", "Xd (light key)", "Xw (light key)"};
    for (std::size_t c = 0; c < r.design.columns.size(); ++c) {
        const ColumnDesign& d = r.design.columns[c];
        const auto lk = static_cast<std::size_t>(d.lightKey);
        const double xd = r.design.profiles[c].front()[lk];
        const double xw = r.design.profiles[c].back()[lk];
        design.push_back({{"column", c + 1}, {"light_key", study.components[lk].name}, {"stages", d.stages},
                          {"feed_stage", d.feedStage}, {"F_kmol_h", d.F}, {"D_kmol_h", d.D}, {"L_kmol_h", d.L},
                          {"V_kmol_h", d.V}, {"B_kmol_h", d.W}, {"xd", xd}, {"xw", xw}});
        designTable.rows.push_back({std::to_string(c + 1), std::to_string(d.stages), std::to_string(d.feedStage),
                                    formatNumber(d.F), formatNumber(d.D), formatNumber(d.L), formatNumber(d.V),
                                    formatNumber(d.W), formatNumber(xd, 8), formatNumber(xw, 8)});
        out.parameters.push_back({study.columns[c].name, std::to_string(d.stages) + " stages, feed on " +
                                                             std::to_string(d.feedStage) + ", L " + formatNumber(d.L) +
                                                             ", V " + formatNumber(d.V) + " kmol/h"});
    }
    out.tables.push_back(designTable);

    Json experiments = Json::array();
    for (std::size_t k = 0; k < r.responses.size(); ++k) {
        const ExperimentResponse& e = r.responses[k];
        Json columns = Json::array();
        for (std::size_t c = 0; c < e.xd.size(); ++c)
            columns.push_back({{"xd", e.xd[c]},
                               {"xw", e.xw[c]},
                               {"drum_level_pct", e.drumLevel[c]},
                               {"reboiler_level_pct", e.reboilerLevel[c]},
                               {"distillate_kmol_h", e.distillate[c]},
                               {"bottoms_kmol_h", e.bottoms[c]}});
        experiments.push_back(
            {{"label", e.label}, {"input", e.input}, {"t_s", e.t_s}, {"value", e.value}, {"columns", columns}});
        out.figures.push_back(responseFigure(e, k, study));
        out.figures.push_back(inputFigure(e, k));
        Table data;
        data.id = "response_" + std::to_string(k + 1);
        data.title = "Open loop, " + e.label;
        data.inReport = false;
        data.columns = {"t_s", e.input};
        for (std::size_t c = 0; c < e.xd.size(); ++c)
            for (const char* name : {"Xd", "Xw", "LT_drum_pct", "LT_reboiler_pct", "D", "B"})
                data.columns.push_back(std::string(name) + std::to_string(c + 1));
        for (std::size_t i = 0; i < e.t_s.size(); ++i) {
            std::vector<std::string> cells{formatNumber(e.t_s[i], 8), formatNumber(e.value[i], 8)};
            for (std::size_t c = 0; c < e.xd.size(); ++c)
                for (const auto* series : {&e.xd[c], &e.xw[c], &e.drumLevel[c], &e.reboilerLevel[c], &e.distillate[c],
                                           &e.bottoms[c]})
                    cells.push_back(formatNumber((*series)[i], 8));
            data.rows.push_back(std::move(cells));
        }
        out.tables.push_back(std::move(data));
    }
    out.result = {{"domain", "column"},
                  {"study", study.name},
                  {"kind", "open_loop"},
                  {"record_s", study.record_s},
                  {"design", design},
                  {"experiments", experiments},
                  {"simulated_per_wall_second", r.wall_s > 0.0 ? r.simulated_s / r.wall_s : 0.0}};

    if (r.identified) {
        const IdentificationResult& id = r.identification;
        Json eigen = Json::array();
        for (const auto& l : id.eigenvalues)
            eigen.push_back({l.real(), l.imag()});
        out.result["identification"] = {{"inputs", id.inputs},
                                        {"outputs", id.outputs},
                                        {"steps_kmol_h", id.steps},
                                        {"gain_step", matrixJson(id.gainStep)},
                                        {"gain_linearised", matrixJson(id.gainLinear)},
                                        {"gain_unit", "(mol/mol) per (kmol/h)"},
                                        {"condition_number_step", id.conditionStep},
                                        {"condition_number_linearised", id.conditionLinear},
                                        {"rga_11", id.rgaStep11},
                                        {"eigenvalues_per_s", eigen},
                                        {"slowest_time_constant_s", id.slowestTimeConstant_s},
                                        {"tail_time_constant_s", id.tailTimeConstant_s}};
        Table gains;
        gains.id = "gains";
        gains.title = "Steady-state gains, (mol/mol) per (kmol/min): ± steps | linearised (−C A⁻¹ B)";
        gains.columns = {"output"};
        for (const std::string& u : id.inputs)
            gains.columns.push_back(u + " steps");
        for (const std::string& u : id.inputs)
            gains.columns.push_back(u + " linearised");
        for (std::size_t i = 0; i < id.outputs.size(); ++i) {
            std::vector<std::string> row{id.outputs[i]};
            for (int pass = 0; pass < 2; ++pass)
                for (std::size_t j = 0; j < id.inputs.size(); ++j) {
                    const Eigen::MatrixXd& G = pass == 0 ? id.gainStep : id.gainLinear;
                    row.push_back(formatNumber(60.0 * G(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)), 5));
                }
            gains.rows.push_back(std::move(row));
        }
        out.tables.push_back(gains);
        Table summary;
        summary.id = "identification";
        summary.title = "Identification at the design point";
        summary.columns = {"quantity", "value"};
        summary.rows = {{"condition number (± steps)", formatNumber(id.conditionStep, 5)},
                        {"condition number (linearised)", formatNumber(id.conditionLinear, 5)},
                        {"RGA λ11, column 1 (± steps)", formatNumber(id.rgaStep11, 5)},
                        {"slowest time constant −1/max Re λ, min", formatNumber(id.slowestTimeConstant_s / 60.0, 5)},
                        {"time constant of the L step's tail, min", formatNumber(id.tailTimeConstant_s / 60.0, 5)},
                        {"relative step size", formatNumber(study.identification.relativeStep, 3)}};
        out.tables.push_back(summary);
        Figure tau;
        tau.id = "time_constants";
        tau.title = "Time constants of the linearised model, −1/Re λ";
        tau.xLabel = "mode (slowest first)";
        tau.yLabel = "time constant, min";
        tau.logY = true;
        Series s;
        s.name = "−1/Re λ";
        s.markers = true;
        s.color = "#1f77b4";
        for (std::size_t i = 0; i < id.eigenvalues.size(); ++i)
            if (id.eigenvalues[i].real() < 0.0) {
                s.x.push_back(static_cast<double>(i + 1));
                s.y.push_back(-1.0 / id.eigenvalues[i].real() / 60.0);
            }
        tau.series.push_back(std::move(s));
        out.figures.push_back(std::move(tau));
    }
    return out;
}

} // namespace verstak::column
