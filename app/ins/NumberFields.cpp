#include "ins/NumberFields.h"

#include <QDoubleSpinBox>
#include <QFormLayout>

#include <cmath>

namespace {

verstak::Json::json_pointer pointerOf(const QString& path)
{
    return verstak::Json::json_pointer(path.toStdString());
}

} // namespace

QDoubleSpinBox* NumberFields::add(QFormLayout* form, const QString& label, const QString& pointer, double lo, double hi,
                                  int decimals, double fallback, const QString& suffix,
                                  std::function<void(const QString&)> changed)
{
    auto* box = new QDoubleSpinBox(form->parentWidget());
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false);
    box->setObjectName(pointer);
    form->addRow(label, box);
    fields_.push_back({pointer, box, fallback});
    QObject::connect(box, &QDoubleSpinBox::valueChanged, box, [changed, label] { changed(label); });
    return box;
}

void NumberFields::show(const verstak::Json& study, const std::function<double(const QString&, double)>& fallbackFor) const
{
    for (const Field& f : fields_)
    {
        const auto p = pointerOf(f.pointer);
        const double fallback = fallbackFor ? fallbackFor(f.pointer, f.fallback) : f.fallback;
        f.box->setValue(study.contains(p) && study.at(p).is_number() ? study.at(p).get<double>() : fallback);
    }
}

void NumberFields::write(verstak::Json& study, const std::function<bool(const QString&)>& skip) const
{
    for (const Field& f : fields_)
    {
        if (skip && skip(f.pointer))
            continue;
        const double v = f.box->value();
        study[pointerOf(f.pointer)] =
            f.box->decimals() == 0 ? verstak::Json(static_cast<long long>(std::llround(v))) : verstak::Json(v);
    }
}
