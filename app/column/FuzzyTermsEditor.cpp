// SPDX-License-Identifier: GPL-3.0-or-later
#include "column/FuzzyTermsEditor.h"

#include "TableWidgets.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

using verstak::cellNumber;
using verstak::cellText;
using verstak::column::FuzzyTerm;
using verstak::column::FuzzyVariable;

namespace {

QString pointsText(const std::vector<double>& points)
{
    QStringList parts;
    for (double p : points)
        parts << verstak::shortNumber(p, 8);
    return parts.join(QLatin1Char(' '));
}

std::vector<double> parsePoints(const QString& text)
{
    std::vector<double> points;
    for (const QString& part : text.split(QRegularExpression(QStringLiteral("[\\s;]+")), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double value = part.toDouble(&ok);
        points.push_back(ok ? value : std::numeric_limits<double>::quiet_NaN());
    }
    return points;
}

} // namespace

FuzzyTermsEditor::FuzzyTermsEditor(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* hint = new QLabel(tr("Membership functions. Shapes: triangle (a b c), trapezoid (a b c d), "
                               "ramp (start end: 0 at start, 1 at end). Points lie in the variable's range."),
                            this);
    hint->setWordWrap(true);
    layout->addWidget(hint);
    ranges_ = verstak::makeTable(this, {tr("Variable"), tr("Low"), tr("High")});
    ranges_->setObjectName(QStringLiteral("fuzzyRanges"));
    ranges_->setMaximumHeight(110);
    layout->addWidget(ranges_);
    terms_ = verstak::makeTable(this, {tr("Variable"), tr("Term"), tr("Shape"), tr("Points")});
    terms_->setObjectName(QStringLiteral("fuzzyTerms"));
    terms_->setMinimumHeight(180);
    // Fit the editor panel's width: no column pushed out of sight behind a scroll bar.
    ranges_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    for (int column : {0, 1, 2})
        terms_->horizontalHeader()->setSectionResizeMode(column, QHeaderView::ResizeToContents);
    terms_->horizontalHeader()->setSectionResizeMode(3, QHeaderView::Stretch);
    layout->addWidget(terms_, 1);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add term"), this);
    auto* remove = new QPushButton(tr("Remove term"), this);
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch(1);
    layout->addLayout(buttons);

    connect(add, &QPushButton::clicked, this, &FuzzyTermsEditor::addTerm);
    connect(remove, &QPushButton::clicked, this, &FuzzyTermsEditor::removeTerm);
    // Queued: the table must not be refilled (by the workspace's showStudy) inside its own
    // itemChanged.
    auto emitOnChange = [this](QTableWidget* table, const QString& description) {
        connect(table, &QTableWidget::itemChanged, this, [this, description] {
            const auto variables = read();
            QMetaObject::invokeMethod(this, [this, variables, description] { emit edited(variables, description); },
                                      Qt::QueuedConnection);
        });
    };
    emitOnChange(ranges_, tr("Edit fuzzy range"));
    emitOnChange(terms_, tr("Edit fuzzy term"));
}

void FuzzyTermsEditor::setVariables(const std::vector<FuzzyVariable>& variables)
{
    shown_ = variables;
    const QSignalBlocker blockRanges(ranges_);
    const QSignalBlocker blockTerms(terms_);
    ranges_->setRowCount(int(variables.size()));
    int termCount = 0;
    for (const FuzzyVariable& v : variables)
        termCount += int(v.terms.size());
    terms_->setRowCount(termCount);
    int row = 0;
    for (std::size_t i = 0; i < variables.size(); ++i) {
        const FuzzyVariable& v = variables[i];
        const QString name = QString::fromStdString(v.name);
        verstak::setRow(ranges_, int(i), {name, verstak::shortNumber(v.low, 8), verstak::shortNumber(v.high, 8)}, true);
        ranges_->item(int(i), 0)->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        for (const FuzzyTerm& t : v.terms) {
            verstak::setRow(terms_, row, {name, QString::fromStdString(t.name), QString::fromStdString(t.shape), pointsText(t.points)}, true);
            terms_->item(row, 0)->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
            terms_->item(row, 0)->setData(Qt::UserRole, int(i));
            ++row;
        }
    }
}

int FuzzyTermsEditor::variableOfRow(int row) const
{
    const QTableWidgetItem* item = row >= 0 ? terms_->item(row, 0) : nullptr;
    return item ? item->data(Qt::UserRole).toInt() : 0;
}

std::vector<FuzzyVariable> FuzzyTermsEditor::read() const
{
    std::vector<FuzzyVariable> variables = shown_;
    for (std::size_t i = 0; i < variables.size() && int(i) < ranges_->rowCount(); ++i) {
        variables[i].low = cellNumber(ranges_, int(i), 1);
        variables[i].high = cellNumber(ranges_, int(i), 2);
        variables[i].terms.clear();
    }
    for (int row = 0; row < terms_->rowCount(); ++row) {
        const int v = variableOfRow(row);
        if (v < 0 || std::size_t(v) >= variables.size())
            continue;
        variables[std::size_t(v)].terms.push_back({cellText(terms_, row, 1).toStdString(),
                                                   cellText(terms_, row, 2).toLower().toStdString(),
                                                   parsePoints(cellText(terms_, row, 3))});
    }
    return variables;
}

void FuzzyTermsEditor::addTerm()
{
    std::vector<FuzzyVariable> variables = shown_;
    const std::size_t v = std::size_t(variableOfRow(terms_->currentRow()));
    if (v >= variables.size())
        return;
    FuzzyVariable& variable = variables[v];
    std::string name = "term";
    for (int n = 2; std::any_of(variable.terms.begin(), variable.terms.end(), [&](const FuzzyTerm& t) { return t.name == name; }); ++n)
        name = "term" + std::to_string(n);
    variable.terms.push_back({name, "triangle", {variable.low, 0.5 * (variable.low + variable.high), variable.high}});
    emit edited(variables, tr("Add fuzzy term"));
}

void FuzzyTermsEditor::removeTerm()
{
    const int row = terms_->currentRow();
    if (row < 0 || row >= terms_->rowCount())
        return;
    std::vector<FuzzyVariable> variables = shown_;
    const std::size_t v = std::size_t(variableOfRow(row));
    if (v >= variables.size())
        return;
    int first = 0; // the variable's first row: rows list the terms variable by variable
    for (std::size_t i = 0; i < v; ++i)
        first += int(variables[i].terms.size());
    const int index = row - first;
    if (index < 0 || std::size_t(index) >= variables[v].terms.size())
        return;
    variables[v].terms.erase(variables[v].terms.begin() + index);
    emit edited(variables, tr("Remove fuzzy term"));
}
