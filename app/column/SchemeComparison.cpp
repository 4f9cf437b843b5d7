#include "column/SchemeComparison.h"

#include "PlotView.h"

#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>

namespace {
const char* const kSchemeIds[SchemeComparison::kSchemes] = {"combined", "feedback"};
}

SchemeComparison::SchemeComparison(QWidget* parent)
    : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* split = new QSplitter(Qt::Vertical, this);
    auto* panelsHost = new QWidget(split);
    auto* panels = new QHBoxLayout(panelsHost);
    panels->setContentsMargins(0, 0, 0, 0);
    for (int s = 0; s < kSchemes; ++s) {
        panels_[std::size_t(s)] = new QGroupBox(s == 0 ? tr("Combined scheme") : tr("Feedback only"), panelsHost);
        auto* grid = new QGridLayout(panels_[std::size_t(s)]);
        grid->setContentsMargins(2, 2, 2, 2);
        grid->setSpacing(2);
        for (std::size_t q = 0; q < kQuantities.size(); ++q) {
            auto* view = new verstak::PlotView(panels_[std::size_t(s)]);
            view->setObjectName(QStringLiteral("%1_%2").arg(QLatin1String(kSchemeIds[s]), QLatin1String(kQuantities[q])));
            view->setMinimumSize(150, 110);
            plots_[std::size_t(s)][q] = view;
            grid->addWidget(view, int(q / 2), int(q % 2));
        }
        panels->addWidget(panels_[std::size_t(s)], 1);
    }
    split->addWidget(panelsHost);
    table_ = new QTableWidget(0, 3, split);
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    split->addWidget(table_);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 0);
    split->setSizes({520, 160});
    layout->addWidget(split);
    linkTimeAxes();
}

void SchemeComparison::clear()
{
    for (auto& column : plots_)
        for (verstak::PlotView* view : column)
            view->clear();
    table_->setRowCount(0);
}

void SchemeComparison::setOutput(const verstak::RunOutput& output)
{
    clear();
    for (int s = 0; s < kSchemes; ++s)
        for (std::size_t q = 0; q < kQuantities.size(); ++q) {
            const std::string id = std::string(kSchemeIds[s]) + "_" + kQuantities[q];
            const auto it = std::find_if(output.figures.begin(), output.figures.end(),
                                         [&](const verstak::Figure& f) { return f.id == id; });
            if (it == output.figures.end())
                continue;
            verstak::Figure figure = *it;
            // The panel's title says the scheme; each small plot names its quantity on the
            // value axis (a title row would take a third of its height), time only at the bottom.
            const std::size_t colon = figure.title.find(": ");
            const std::string quantity = colon != std::string::npos ? figure.title.substr(colon + 2) : figure.title;
            figure.yLabel = quantity + ", " + figure.yLabel;
            figure.title.clear();
            if (q + 2 < kQuantities.size())
                figure.xLabel.clear();
            verstak::PlotView* view = plots_[std::size_t(s)][q];
            view->setFigure(std::move(figure));
            view->customPlot()->legend->setVisible(false); // the context menu shows it
        }
    // The same scale on both sides: each quantity's value range is the union of the two.
    for (std::size_t q = 0; q < kQuantities.size(); ++q) {
        QCPRange x, y;
        bool any = false;
        for (int s = 0; s < kSchemes; ++s) {
            verstak::PlotView* view = plots_[std::size_t(s)][q];
            if (view->figure().series.empty())
                continue;
            const auto [x0, x1] = view->xRange();
            const auto [y0, y1] = view->yRange();
            if (!any) {
                x = QCPRange(x0, x1);
                y = QCPRange(y0, y1);
                any = true;
            } else {
                x.expand(QCPRange(x0, x1));
                y.expand(QCPRange(y0, y1));
            }
        }
        if (!any)
            continue;
        for (int s = 0; s < kSchemes; ++s) {
            QCustomPlot* plot = plots_[std::size_t(s)][q]->customPlot();
            plot->xAxis->setRange(x);
            plot->yAxis->setRange(y);
            plot->replot();
        }
    }
    // The core's comparison table.
    for (const verstak::Table& t : output.tables) {
        if (t.id != "comparison")
            continue;
        table_->setColumnCount(int(t.columns.size()));
        QStringList headers;
        for (const std::string& c : t.columns)
            headers << QString::fromStdString(c);
        table_->setHorizontalHeaderLabels(headers);
        table_->setRowCount(int(t.rows.size()));
        for (std::size_t r = 0; r < t.rows.size(); ++r)
            for (std::size_t c = 0; c < t.rows[r].size(); ++c)
                table_->setItem(int(r), int(c), new QTableWidgetItem(QString::fromStdString(t.rows[r][c])));
        table_->resizeColumnsToContents();
    }
}

void SchemeComparison::linkTimeAxes()
{
    // Zooming or panning time in one plot moves all twelve (setRange only emits on a change,
    // so the links do not recurse).
    for (auto& column : plots_)
        for (verstak::PlotView* source : column) {
            QCustomPlot* from = source->customPlot();
            connect(from->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this, from](const QCPRange& range) {
                for (auto& targets : plots_)
                    for (verstak::PlotView* target : targets) {
                        QCustomPlot* to = target->customPlot();
                        if (to == from || to->xAxis->range() == range)
                            continue;
                        to->xAxis->setRange(range);
                        to->replot(QCustomPlot::rpQueuedReplot);
                    }
            });
        }
}
