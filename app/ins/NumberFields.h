// Spin boxes bound to numbers of a study at JSON pointers ("/gnss/period_s"), shared by
// the INS tab's simulation and log editors.
#pragma once

#include "io/json.h"

#include <QList>
#include <QString>

#include <functional>

class QDoubleSpinBox;
class QFormLayout;

class NumberFields
{
public:
    /// A spin box for the number at `pointer`, with `fallback` when the study has none;
    /// `changed` is called with the label when the user changes it. Its object name is the pointer.
    QDoubleSpinBox* add(QFormLayout* form, const QString& label, const QString& pointer, double lo, double hi,
                        int decimals, double fallback, const QString& suffix, std::function<void(const QString&)> changed);
    /// Show the study's numbers; `fallbackFor(pointer, fallback)` may change a default.
    void show(const verstak::Json& study,
              const std::function<double(const QString&, double)>& fallbackFor = {}) const;
    /// Write every number into `study` (integers where the box has no decimals), except
    /// those `skip` names.
    void write(verstak::Json& study, const std::function<bool(const QString&)>& skip = {}) const;

private:
    struct Field
    {
        QString pointer;
        QDoubleSpinBox* box;
        double fallback;
    };
    QList<Field> fields_;
};
