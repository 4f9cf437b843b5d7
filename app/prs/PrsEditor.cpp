#include "prs/PrsEditor.h"

#include "common/output.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

using verstak::Json;

namespace {

/// The JSON value at a dotted path, or null.
const Json* at(const Json& root, const std::string& path)
{
    const Json* node = &root;
    std::size_t from = 0;
    while (from <= path.size())
    {
        const std::size_t dot = path.find('.', from);
        const std::string key = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
        if (!node->is_object() || !node->contains(key))
            return nullptr;
        node = &(*node)[key];
        if (dot == std::string::npos)
            break;
        from = dot + 1;
    }
    return node;
}

void setAt(Json& root, const std::string& path, const Json& value)
{
    Json* node = &root;
    std::size_t from = 0;
    for (;;)
    {
        const std::size_t dot = path.find('.', from);
        const std::string key = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
        if (dot == std::string::npos)
        {
            (*node)[key] = value;
            return;
        }
        if (!(*node)[key].is_object())
            (*node)[key] = Json::object();
        node = &(*node)[key];
        from = dot + 1;
    }
}

const char* kInvalidStyle = "background: #fde2e4; border: 1px solid #b00020;";

} // namespace

PrsEditor::PrsEditor(QWidget* parent) : QWidget(parent), column_(new QVBoxLayout(this)), derived_(new QLabel(this))
{
    column_->setContentsMargins(0, 0, 0, 0);
    const auto mm = tr(" mm");
    QVBoxLayout* g = addGroup(tr("Mechanism"));
    addChoice(g, "type", tr("Type"),
              {{tr("standard planetary"), "standard"},
               {tr("inverted"), "inverted"},
               {tr("recirculating (grooved rollers)"), "recirculating"},
               {tr("differential (grooved rollers and nut)"), "differential"}},
              tr("Which lead condition the starts and hands must satisfy (README, PRS)"));
    addNumber(g, "pitch_mm", tr("Pitch"), 0.05, 50, 3, mm, 2.0, tr("The same pitch on screw, rollers and nut"));
    addNumber(g, "profile_angle_deg", tr("Profile angle"), 20, 140, 2, tr("°"), 90, tr("Included angle 2α of the thread"));
    addNumber(g, "engaged_length_mm", tr("Engaged length"), 0.05, 100000, 2, mm, 60,
              tr("Threads per roller and side: floor(length / pitch) + 1"));

    auto part = [&](const QString& title, const std::string& key, bool nut) {
        QVBoxLayout* box = addGroup(title);
        if (key == "rollers")
            addInteger(box, "rollers.count", tr("Number of rollers"), 1, 64, 5, tr("Equally spaced around the screw"));
        addInteger(box, key + ".starts", tr("Starts"), 0, 100, 1, tr("0 = annular grooves (no helix)"));
        addChoice(box, key + ".hand", tr("Hand"), {{tr("right"), "right"}, {tr("left"), "left"}});
        addNumber(box, key + ".pitch_diameter_mm", tr("Pitch diameter"), 0.1, 10000, 3, mm, 10);
        addNumber(box, key + ".crest_diameter_mm", nut ? tr("Crest (minor) diameter") : tr("Crest diameter"), 0.1,
                  10000, 3, mm, 10);
        addNumber(box, key + ".root_diameter_mm", nut ? tr("Root (major) diameter") : tr("Root diameter"), 0.1, 10000, 3,
                  mm, 10, tr("Inner end of the working flank; the relieved root below is not modelled"));
        addNumber(box, key + ".tooth_thickness_mm", tr("Tooth thickness"), 0.0005, 50, 4, mm, 1.0,
                  tr("Axial, on the pitch diameter (p/2 if not set)"));
        if (nut)
            addNumber(box, "nut.outer_diameter_mm", tr("Outer diameter"), 0.1, 20000, 2, mm, 0,
                      tr("For the nut's axial compliance (elastic bodies)"));
        if (key == "rollers")
        {
            addChoice(box, "rollers.flank", tr("Flank profile"),
                      {{tr("convex arc"), "arc"}, {tr("straight"), "straight"}});
            addNumber(box, "rollers.profile_radius_mm", tr("Arc radius"), 0.01, 10000, 4, mm, 1,
                      tr("r / sin α puts the arc's centre on the roller axis"));
        }
    };
    part(tr("Screw"), "screw", false);
    part(tr("Nut"), "nut", true);
    part(tr("Rollers"), "rollers", false);

    QVBoxLayout* material = addGroup(tr("Material"));
    addNumber(material, "material.E_GPa", tr("Young's modulus"), 1, 1500, 1, tr(" GPa"), 206);
    addNumber(material, "material.poisson", tr("Poisson's ratio"), 0, 0.49, 3, {}, 0.3);

    QVBoxLayout* load = addGroup(tr("Load and model"));
    addNumber(load, "load.axial_N", tr("Axial load"), 0.001, 1e8, 1, tr(" N"), 1000);
    addList(load, "load.stiffness_loads_N", tr("Stiffness at (N)"), tr("Loads, comma-separated"));
    addInteger(load, "load.curve_points", tr("Curve points"), 3, 201, 21, tr("Force–displacement points per direction"));
    addChoice(load, "model.bodies", tr("Bodies"),
              {{tr("rigid (Hertz only, the article)"), "rigid"}, {tr("elastic cores and teeth"), "elastic"}});
    addChoice(load, "model.curvatures", tr("Curvatures"),
              {{tr("article's flank radii"), "article"}, {tr("at the contact points"), "contact_points"}});
    addChoice(load, "model.nut_support", tr("Nut held at"),
              {{tr("the loaded end"), "same_end"}, {tr("the opposite end"), "opposite_end"}});

    QVBoxLayout* tolerance = addGroup(tr("Tolerances (± half field)"));
    for (const auto& [key, name] : {std::pair{"pitch_mm", tr("pitch")}, {"diameter_mm", tr("diameter")}})
        for (const auto& [body, bodyName] : {std::pair{"screw", tr("screw")}, {"roller", tr("roller")}, {"nut", tr("nut")}})
            addNumber(tolerance, std::string("tolerances.") + key + "." + body, name + ", " + bodyName, 0, 10, 4, mm, 0);
    addNumber(tolerance, "tolerances.sigmas", tr("Tolerance = ± kσ, k"), 1, 10, 2, {}, 3);

    QVBoxLayout* mc = addGroup(tr("Monte Carlo"));
    addInteger(mc, "monte_carlo.samples", tr("Samples"), 0, 1000000, 0, tr("Sets of parts drawn within the tolerances"));
    addInteger(mc, "monte_carlo.seed", tr("Seed"), 0, 2000000000, 1, tr("The same seed gives the same result"));
    addInteger(mc, "monte_carlo.threads", tr("Threads"), 0, 256, 0, tr("0 = all cores; the result does not depend on it"));

    derived_->setWordWrap(true);
    derived_->setObjectName(QStringLiteral("prsDerived"));
    column_->addWidget(derived_);
}

QVBoxLayout* PrsEditor::addGroup(const QString& title)
{
    auto* box = new QGroupBox(title, this);
    auto* layout = new QVBoxLayout(box);
    layout->setSpacing(3);
    column_->addWidget(box);
    return layout;
}

void PrsEditor::addRow(QVBoxLayout* group, const QString& label, QWidget* input, const QString& tip)
{
    auto* row = new QHBoxLayout;
    auto* text = new QLabel(label);
    text->setMinimumWidth(150);
    row->addWidget(text);
    row->addWidget(input, 1);
    input->setToolTip(tip);
    input->setProperty("prsTip", tip);
    group->addLayout(row);
}

void PrsEditor::changed(const Binding& binding, const QString& label)
{
    if (showing_)
        return;
    Json next = study_;
    setAt(next, binding.path, binding.read());
    study_ = next;
    emit edited(next, tr("Edit %1").arg(label));
}

void PrsEditor::addNumber(QVBoxLayout* group, const std::string& path, const QString& label, double min, double max,
                          int decimals, const QString& suffix, double fallback, const QString& tip)
{
    auto* box = new QDoubleSpinBox(this);
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false); // one edit per value, not per keystroke
    box->setObjectName(QString::fromStdString(path));
    addRow(group, label, box, tip);
    Binding b{path, box, [box] { return Json(box->value()); },
              [box, fallback](const Json& v) { box->setValue(v.is_number() ? v.get<double>() : fallback); }};
    bindings_.push_back(b);
    labels_[path] = label;
    connect(box, &QDoubleSpinBox::valueChanged, this, [this, b, label] { changed(b, label); });
}

void PrsEditor::addInteger(QVBoxLayout* group, const std::string& path, const QString& label, int min, int max,
                           int fallback, const QString& tip)
{
    auto* box = new QSpinBox(this);
    box->setRange(min, max);
    box->setKeyboardTracking(false);
    box->setObjectName(QString::fromStdString(path));
    addRow(group, label, box, tip);
    Binding b{path, box, [box] { return Json(box->value()); },
              [box, fallback](const Json& v) { box->setValue(v.is_number() ? v.get<int>() : fallback); }};
    bindings_.push_back(b);
    labels_[path] = label;
    connect(box, &QSpinBox::valueChanged, this, [this, b, label] { changed(b, label); });
}

void PrsEditor::addChoice(QVBoxLayout* group, const std::string& path, const QString& label,
                          const std::vector<std::pair<QString, std::string>>& options, const QString& tip)
{
    auto* box = new QComboBox(this);
    for (const auto& [text, id] : options)
        box->addItem(text, QString::fromStdString(id));
    box->setObjectName(QString::fromStdString(path));
    addRow(group, label, box, tip);
    Binding b{path, box, [box] { return Json(box->currentData().toString().toStdString()); },
              [box](const Json& v) {
                  const int index = v.is_string() ? box->findData(QString::fromStdString(v.get<std::string>())) : 0;
                  box->setCurrentIndex(std::max(0, index));
              }};
    bindings_.push_back(b);
    labels_[path] = label;
    connect(box, &QComboBox::currentIndexChanged, this, [this, b, label] { changed(b, label); });
}

void PrsEditor::addList(QVBoxLayout* group, const std::string& path, const QString& label, const QString& tip)
{
    auto* edit = new QLineEdit(this);
    edit->setObjectName(QString::fromStdString(path));
    addRow(group, label, edit, tip);
    Binding b{path, edit,
              [edit] {
                  Json list = Json::array();
                  for (const QString& item : edit->text().split(QLatin1Char(','), Qt::SkipEmptyParts))
                  {
                      bool ok = false;
                      const double v = item.trimmed().toDouble(&ok);
                      list.push_back(ok ? Json(v) : Json(item.trimmed().toStdString())); // the validator names a bad one
                  }
                  return list;
              },
              [edit](const Json& v) {
                  QStringList items;
                  if (v.is_array())
                      for (const auto& item : v)
                          items << (item.is_number() ? QString::fromStdString(verstak::formatNumber(item.get<double>(), 8))
                                                     : QString::fromStdString(item.dump()));
                  edit->setText(items.join(QStringLiteral(", ")));
              }};
    bindings_.push_back(b);
    labels_[path] = label;
    connect(edit, &QLineEdit::editingFinished, this, [this, b, label] { changed(b, label); });
}

void PrsEditor::showStudy(const Json& study)
{
    showing_ = true;
    study_ = study;
    for (const Binding& b : bindings_)
    {
        const Json* value = at(study, b.path);
        b.show(value ? *value : Json());
    }
    // Hands mean nothing for grooves.
    for (const std::string part : {"screw", "nut", "rollers"})
        if (QWidget* hand = fieldWidget(part + ".hand"))
        {
            const Json* starts = at(study, part + ".starts");
            hand->setEnabled(!starts || !starts->is_number() || starts->get<int>() != 0);
        }
    if (QWidget* radius = fieldWidget("rollers.profile_radius_mm"))
    {
        const Json* flank = at(study, "rollers.flank");
        radius->setEnabled(!flank || !flank->is_string() || flank->get<std::string>() == "arc");
    }
    showing_ = false;
}

QWidget* PrsEditor::fieldWidget(const std::string& fieldPath) const
{
    for (const Binding& b : bindings_)
        if (b.path == fieldPath)
            return b.widget;
    return nullptr;
}

bool PrsEditor::markInvalid(const std::string& fieldPath, const QString& message)
{
    for (const Binding& b : bindings_)
    {
        b.widget->setStyleSheet(QString());
        b.widget->setToolTip(b.widget->property("prsTip").toString());
    }
    if (fieldPath.empty())
        return true;
    // "stiffness_loads_N[2]" and "tolerances.pitch_mm" name the input that edits them.
    std::string path = fieldPath.substr(0, fieldPath.find('['));
    for (;;)
    {
        if (QWidget* w = fieldWidget(path))
        {
            w->setStyleSheet(QString::fromLatin1(kInvalidStyle));
            w->setToolTip(message);
            return true;
        }
        const auto dot = path.rfind('.');
        if (dot == std::string::npos)
            return false;
        path = path.substr(0, dot);
    }
}

void PrsEditor::setDerived(const QString& text)
{
    derived_->setText(text);
}
