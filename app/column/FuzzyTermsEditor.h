// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fuzzy regulator P4's variables and membership functions as two editable tables: each
// variable's range, and each term's name, shape and points. Every edit emits the whole
// variable set; the workspace validates it as part of the study, so a bad term (points that
// decrease, a point outside the range, a name the rules no longer find) is refused with the
// validator's message naming the term, and an accepted edit is one undo step.
#pragma once

#include "column/study.h"

#include <QWidget>

#include <vector>

class QTableWidget;

class FuzzyTermsEditor : public QWidget
{
    Q_OBJECT
public:
    explicit FuzzyTermsEditor(QWidget* parent = nullptr);

    /// Show `variables` (signals blocked: showing is not an edit).
    void setVariables(const std::vector<verstak::column::FuzzyVariable>& variables);
    QTableWidget* ranges() const { return ranges_; }
    QTableWidget* terms() const { return terms_; }
    /// Add a triangle spanning the range of the selected term's variable (Xd if none).
    void addTerm();
    /// Remove the selected term.
    void removeTerm();

signals:
    void edited(const std::vector<verstak::column::FuzzyVariable>& variables, const QString& description);

private:
    /// The tables as variables; unreadable numbers become NaN, which the validator names.
    std::vector<verstak::column::FuzzyVariable> read() const;
    int variableOfRow(int row) const;

    QTableWidget* ranges_ = nullptr;
    QTableWidget* terms_ = nullptr;
    std::vector<verstak::column::FuzzyVariable> shown_;
};
