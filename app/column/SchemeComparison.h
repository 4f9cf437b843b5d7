// The Scheme comparison page of the Column tab: the combined scheme (left) and plain
// feedback (right) side by side — Xd and Xw of each stage with their bands, distillate
// flows and steam — on the same scales with linked time axes, above the core's comparison
// table. Every curve is a per-scheme Figure of the core's `column run` output.
#pragma once

#include "common/output.h"

#include <QWidget>

#include <array>

namespace verstak {
class PlotView;
}
class QGroupBox;
class QTableWidget;

class SchemeComparison : public QWidget
{
    Q_OBJECT
public:
    /// The quantities of a panel, in grid order; a figure id is "<scheme>_<quantity>".
    static constexpr std::array<const char*, 6> kQuantities = {"xd_stage1", "xw_stage1", "xd_stage2",
                                                              "xw_stage2", "distillate", "steam"};
    static constexpr int kSchemes = 2; ///< 0 combined (left), 1 feedback (right)

    explicit SchemeComparison(QWidget* parent = nullptr);

    /// Show a `column run` output; the panels and the table are emptied first.
    void setOutput(const verstak::RunOutput& output);
    void clear();
    verstak::PlotView* plot(int scheme, int quantity) const { return plots_[std::size_t(scheme)][std::size_t(quantity)]; }
    QTableWidget* table() const { return table_; }

private:
    void linkTimeAxes();

    std::array<QGroupBox*, kSchemes> panels_{};
    std::array<std::array<verstak::PlotView*, kQuantities.size()>, kSchemes> plots_{};
    QTableWidget* table_ = nullptr;
};
