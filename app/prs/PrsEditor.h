// The PRS geometry editor: one input per study field (type, pitch and profile, screw, nut
// and rollers, material, load, body model, tolerances, Monte Carlo), each bound to its
// JSON path. Every change is reported as the edited study; the field a validation error
// names is marked in red with the error as its tooltip.
#pragma once

#include "io/json.h"

#include <QString>
#include <QWidget>

#include <functional>
#include <map>
#include <string>
#include <vector>

class QLabel;
class QVBoxLayout;

class PrsEditor : public QWidget
{
    Q_OBJECT
public:
    explicit PrsEditor(QWidget* parent = nullptr);

    /// Show `study` in the inputs (no edited() signals while doing so).
    void showStudy(const verstak::Json& study);
    /// Mark the input of `fieldPath` ("rollers.count") as invalid with `message`; an empty
    /// path clears every mark. Returns false if no input edits that field.
    bool markInvalid(const std::string& fieldPath, const QString& message);
    /// The input bound to `fieldPath`, or nullptr.
    QWidget* fieldWidget(const std::string& fieldPath) const;
    /// A line of derived quantities under the inputs (centre distance, lead angles …).
    void setDerived(const QString& text);

signals:
    void edited(const verstak::Json& study, const QString& description);

private:
    struct Binding
    {
        std::string path;
        QWidget* widget = nullptr;
        std::function<verstak::Json()> read;           ///< the input's value as JSON
        std::function<void(const verstak::Json&)> show; ///< show a value (null = the default)
    };
    void addNumber(QVBoxLayout* group, const std::string& path, const QString& label, double min, double max,
                   int decimals, const QString& suffix, double fallback, const QString& tip = {});
    void addInteger(QVBoxLayout* group, const std::string& path, const QString& label, int min, int max, int fallback,
                    const QString& tip = {});
    void addChoice(QVBoxLayout* group, const std::string& path, const QString& label,
                   const std::vector<std::pair<QString, std::string>>& options, const QString& tip = {});
    void addList(QVBoxLayout* group, const std::string& path, const QString& label, const QString& tip);
    QVBoxLayout* addGroup(const QString& title);
    void changed(const Binding& binding, const QString& label);
    void addRow(QVBoxLayout* group, const QString& label, QWidget* input, const QString& tip);

    QVBoxLayout* column_;
    std::vector<Binding> bindings_;
    std::map<std::string, QString> labels_;
    verstak::Json study_;
    QLabel* derived_;
    bool showing_ = false;
};
