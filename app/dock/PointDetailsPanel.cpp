#include "dock/PointDetailsPanel.h"

#include "common/output.h"

#include <QComboBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace {

const QString kCommonPrefix = QStringLiteral("common ");

QString number(const verstak::Json& value, int digits = 4)
{
    return value.is_number() ? QString::fromStdString(verstak::formatNumber(value.get<double>(), digits))
                             : QStringLiteral("—");
}

QString triple(const verstak::Json& values, int digits = 4)
{
    if (!values.is_array() || values.size() != 3)
        return QStringLiteral("—");
    return number(values[0], digits) + QStringLiteral(", ") + number(values[1], digits) + QStringLiteral(", ") +
           number(values[2], digits);
}

/// A coordinate with 0.1 mm kept (grid eastings of 150 000 m).
QString fixed(const verstak::Json& value)
{
    return value.is_number() ? QString::number(value.get<double>(), 'f', 4) : QStringLiteral("—");
}

QString row(const QString& label, const QString& value)
{
    return QStringLiteral("<tr><td>%1</td><td align=\"right\">%2</td></tr>").arg(label, value);
}

QString heading(const QString& text)
{
    return QStringLiteral("<tr><td colspan=\"2\"><b>%1</b></td></tr>").arg(text);
}

} // namespace

PointDetailsPanel::PointDetailsPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* hint = new QLabel(tr("Click a point or a station in the 3D view, or choose:"), this);
    hint->setWordWrap(true);
    chooser_ = new QComboBox(this);
    chooser_->setObjectName(QStringLiteral("pointChooser"));
    browser_ = new QTextBrowser(this);
    browser_->setObjectName(QStringLiteral("pointDetails"));
    browser_->setOpenLinks(false);
    layout->addWidget(hint);
    layout->addWidget(chooser_);
    layout->addWidget(browser_, 1);
    connect(chooser_, &QComboBox::activated, this, [this](int index) { showItem(chooser_->itemData(index).toString()); });
    clear(tr("Run the study to see the numbers of its points."));
}

void PointDetailsPanel::clear(const QString& message)
{
    result_ = verstak::Json();
    current_.clear();
    chooser_->clear();
    browser_->setPlainText(message);
}

void PointDetailsPanel::setResult(const verstak::Json& result)
{
    const QString previous = current_;
    result_ = result;
    {
        const QSignalBlocker blocker(chooser_);
        chooser_->clear();
        for (const auto& p : result_.value("points", verstak::Json::array()))
        {
            const QString name = QString::fromStdString(p.value("name", std::string()));
            chooser_->addItem(tr("Point %1").arg(name), name);
        }
        QStringList stations;
        for (const auto& p : result_.value("points", verstak::Json::array()))
            for (const auto& s : p.value("setting_out", verstak::Json::array()))
                if (const QString name = QString::fromStdString(s.value("station", std::string())); !stations.contains(name))
                    stations << name;
        for (const QString& s : stations)
            chooser_->addItem(tr("Station %1").arg(s), s);
    }
    current_.clear();
    if (previous.isEmpty() || !showItem(previous))
        showItem(chooser_->count() > 0 ? chooser_->itemData(0).toString() : QString());
}

bool PointDetailsPanel::showItem(const QString& picked)
{
    // The 3D view labels a point nobody measured "P2 (not measured)".
    const QString label = picked.section(QStringLiteral(" ("), 0, 0);
    QString html;
    for (const auto& p : result_.value("points", verstak::Json::array()))
        if (QString::fromStdString(p.value("name", std::string())) == label)
            html = pointHtml(p);
    if (html.isEmpty() && label.startsWith(kCommonPrefix))
        html = commonPointHtml(label.mid(kCommonPrefix.size()));
    if (html.isEmpty())
        html = stationHtml(label);
    if (html.isEmpty())
        return false;
    current_ = label;
    browser_->setHtml(html);
    const int index = chooser_->findData(label);
    const QSignalBlocker blocker(chooser_);
    chooser_->setCurrentIndex(index);
    return true;
}

QString PointDetailsPanel::text() const
{
    return browser_->toPlainText();
}

QString PointDetailsPanel::pointHtml(const verstak::Json& p) const
{
    const QString name = QString::fromStdString(p.value("name", std::string()));
    QString html = QStringLiteral("<h3>%1</h3><p>%2</p><table cellspacing=\"2\" cellpadding=\"1\" width=\"100%\">")
                       .arg(tr("Point %1").arg(name), tr("block %1").arg(QString::fromStdString(p.value("block", std::string()))));
    html += row(tr("drawing x1, y1, z1, m"), triple(p["drawing_m"], 6));
    const verstak::Json& nominal = p["nominal_dock_m"];
    html += row(tr("nominal x, y, z (dock), m"),
                nominal.is_array() && nominal.size() == 3
                    ? fixed(nominal[0]) + QStringLiteral(", ") + fixed(nominal[1]) + QStringLiteral(", ") + fixed(nominal[2])
                    : QStringLiteral("—"));

    html += heading(tr("Setting-out angles"));
    for (const auto& s : p.value("setting_out", verstak::Json::array()))
        html += row(tr("%1: A, φ, °").arg(QString::fromStdString(s.value("station", std::string()))),
                    number(s["A_deg"], 9) + QStringLiteral(", ") + number(s["phi_deg"], 9));

    const verstak::Json& hit = p["intersection"];
    if (!p.value("measured", false))
    {
        html += heading(tr("Not measured"));
        html += row(tr("measured lines of sight"), QString::number(p.value("sightings", 0)) + tr(" (2 needed)"));
        html += row(tr("intersection angle γ (plan), °"),
                    number(hit["angle_deg"], 4) + QStringLiteral(" (") + number(hit["horizontal_angle_deg"], 4) +
                        QStringLiteral(")"));
    }
    else
    {
        html += heading(tr("Measured point (%1)").arg(QString::fromStdString(hit.value("method", std::string()))));
        html += row(tr("x, y, z, m"), fixed(hit["x_m"]) + QStringLiteral(", ") + fixed(hit["y_m"]) +
                                          QStringLiteral(", ") + fixed(hit["z_m"]));
        html += row(tr("miss distance, mm"), number(hit["miss_mm"], 3));
        html += row(tr("intersection angle γ (plan), °"),
                    number(hit["angle_deg"], 4) + QStringLiteral(" (") + number(hit["horizontal_angle_deg"], 4) +
                        QStringLiteral(")"));
        const verstak::Json solutions = p.value("solutions", verstak::Json::object());
        for (const auto& [key, label] : {std::pair{"min_distance", tr("minimum distance − adjustment, mm")},
                                         std::pair{"plane_trig", tr("plane + trig. heights − adjustment, mm")}})
            if (solutions.contains(key) && solutions[key].contains("minus_adjustment_mm"))
                html += row(label, triple(solutions[key]["minus_adjustment_mm"], 3));
        if (p.contains("adjustment"))
        {
            html += row(tr("σ a priori x, y, z, mm"), triple(p["adjustment"]["a_priori"]["std_mm"], 3));
            html += row(tr("σ a posteriori x, y, z, mm"), triple(p["adjustment"]["a_posteriori"]["std_mm"], 3));
        }

        html += heading(tr("Deviation from the drawing (ship frame)"));
        html += row(tr("dx1, dy1, dz1, mm"), triple(p["deviation"]["d_mm"], 3));
        html += row(tr("|d|, mm"), number(p["deviation"]["norm_mm"], 3));
        if (p.contains("deviation_fitted_pose"))
        {
            html += row(tr("to the fitted pose dx1, dy1, dz1, mm"), triple(p["deviation_fitted_pose"]["d_mm"], 3));
            html += row(tr("to the fitted pose |d|, mm"), number(p["deviation_fitted_pose"]["norm_mm"], 3));
        }
    }

    const verstak::Json& worst = p["worst_case"];
    html += heading(tr("Worst case of (7), all sign combinations (dock frame)"));
    static const char* const axes[] = {"x", "y", "z"};
    for (std::size_t a = 0; a < 3; ++a)
        html += row(tr("%1: min … max, mm").arg(QLatin1String(axes[a])),
                    number(worst["min_mm"][a], 3) + QStringLiteral(" … ") + number(worst["max_mm"][a], 3));

    const verstak::Json& cov = p["covariance"];
    html += heading(tr("First order (dock frame)"));
    html += row(tr("σ x, y, z, mm"), triple(cov["std_mm"], 3));
    html += row(tr("ellipsoid semi-axes 1σ, mm"), triple(cov["ellipsoid_semi_axes_1sigma_mm"], 3));

    const verstak::Json& mc = p["monte_carlo"];
    html += heading(tr("Monte Carlo, JCGM 101 (dock frame)"));
    html += row(tr("σ x, y, z, mm"), triple(mc["std_mm"], 3));
    const QString coverage = number(mc.value("coverage", verstak::Json(0.95)).get<double>() * 100.0, 3);
    for (std::size_t a = 0; a < 3; ++a)
        html += row(tr("%1 % interval %2, mm").arg(coverage, QLatin1String(axes[a])),
                    QStringLiteral("[") + number(mc["interval_95_mm"][a][0], 3) + QStringLiteral(", ") +
                        number(mc["interval_95_mm"][a][1], 3) + QStringLiteral("]"));
    html += row(tr("trials"), QString::number(mc.value("trials", 0LL)) +
                                  (mc.value("converged", false) ? QString() : tr(" (not converged)")));
    html += QStringLiteral("</table>");
    return html;
}

QString PointDetailsPanel::stationHtml(const QString& station) const
{
    QString rows;
    for (const auto& p : result_.value("points", verstak::Json::array()))
        for (const auto& s : p.value("setting_out", verstak::Json::array()))
            if (QString::fromStdString(s.value("station", std::string())) == station)
                rows += row(tr("%1: A, φ, °").arg(QString::fromStdString(p.value("name", std::string()))),
                            number(s["A_deg"], 9) + QStringLiteral(", ") + number(s["phi_deg"], 9));
    if (rows.isEmpty())
        return {};
    return QStringLiteral("<h3>%1</h3><table cellspacing=\"2\" cellpadding=\"1\" width=\"100%\">%2%3</table>")
        .arg(tr("Station %1").arg(station), heading(tr("Setting-out angles of its points")), rows);
}

QString PointDetailsPanel::commonPointHtml(const QString& name) const
{
    QString rows;
    for (const auto& tie : result_.value("ties", verstak::Json::array()))
        for (const auto& used : tie.value("common_points", verstak::Json::array()))
            if (QString::fromStdString(used.get<std::string>()) == name)
                rows += row(tr("tie of base %1: rms residual, mm").arg(tie.value("base", 0)), number(tie["rms_residual_mm"], 3));
    if (rows.isEmpty())
        rows = row(tr("measured ties"), tr("none (no measured angles from both bases)"));
    return QStringLiteral("<h3>%1</h3><table cellspacing=\"2\" cellpadding=\"1\" width=\"100%\">%2</table>")
        .arg(tr("Common point %1").arg(name), rows);
}
