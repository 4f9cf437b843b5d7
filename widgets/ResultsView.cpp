#include "ResultsView.h"

#include <algorithm>

#include "CoreText.h"
#include "FigureExport.h"
#include "PlotView.h"
#include "SceneRenderer.h"
#include "VtkView.h"

#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QHeaderView>
#include <QMenu>
#include <QMessageBox>
#include <QTableWidget>

using verstak::coreText;
using verstak::PlotView;

namespace {
// A table header item's English column name, kept next to its translated text.
constexpr int kEnglishColumnRole = Qt::UserRole + 1;
} // namespace

ResultsView::ResultsView(QWidget* parent) : QTabWidget(parent)
{
    setDocumentMode(true);
}

PlotView* ResultsView::currentPlot() const
{
    return qobject_cast<PlotView*>(currentWidget());
}

void ResultsView::clearOutput()
{
    while (count() > 0)
    {
        QWidget* w = widget(0);
        removeTab(0);
        w->deleteLater();
    }
    plots_.clear();
    scenes_.clear();
    tables_.clear();
    sceneOrder_.clear();
}

void ResultsView::setOutput(const verstak::RunOutput& output)
{
    const QString current = currentIndex() >= 0 ? tabText(currentIndex()) : QString();
    QSet<QWidget*> used;

    int position = 0;
    auto place = [&](QWidget* w, const QString& title) {
        const int at = indexOf(w);
        if (at < 0)
            insertTab(position, w, title);
        else
        {
            if (at != position)
                tabBar()->moveTab(at, position);
            setTabText(position, title);
        }
        // Long figure titles make tabs unreadable: elide them, full title in the tooltip.
        setTabText(position, title.size() > 22 ? title.left(20) + QStringLiteral("…") : title);
        setTabToolTip(position, title);
        used.insert(w);
        ++position;
    };

    for (const auto& figure : output.figures)
    {
        const QString id = QString::fromStdString(figure.id);
        PlotView* view = plots_.value(id);
        if (!view)
            plots_.insert(id, view = new PlotView(this));
        view->setFigure(figure);
        place(view, coreText(figure.title));
    }
    sceneOrder_.clear();
    for (const auto& scene : output.scenes)
    {
        const QString id = QString::fromStdString(scene.id);
        VtkView* view = scenes_.value(id);
        if (!view)
            scenes_.insert(id, view = new VtkView(this));
        view->setScene(scene);
        view->resetCamera();
        view->update();
        sceneOrder_ << id;
        place(view, coreText(scene.title));
    }
    for (const auto& table : output.tables)
    {
        if (!table.inReport)
            continue;
        const QString id = QString::fromStdString(table.id);
        QTableWidget* view = tables_.value(id);
        if (!view)
        {
            view = new QTableWidget(this);
            view->setEditTriggers(QAbstractItemView::NoEditTriggers);
            view->setAlternatingRowColors(true);
            view->setContextMenuPolicy(Qt::CustomContextMenu);
            connect(view, &QWidget::customContextMenuRequested, this, [this, view](const QPoint& at) {
                QMenu menu;
                menu.addAction(tr("Copy table"), [this, view] { copyTable(view->objectName()); });
                menu.addAction(tr("Export CSV…"), [this, view] { exportTableInteractively(view->objectName()); });
                menu.exec(view->viewport()->mapToGlobal(at));
            });
            tables_.insert(id, view);
        }
        view->setObjectName(id);
        fillTable(view, table);
        place(view, coreText(table.title));
    }

    // Views of figures/scenes/tables that this output no longer has.
    for (int i = count() - 1; i >= 0; --i)
    {
        QWidget* w = widget(i);
        if (used.contains(w))
            continue;
        removeTab(i);
        for (auto it = plots_.begin(); it != plots_.end(); ++it)
            if (it.value() == w)
            {
                plots_.erase(it);
                break;
            }
        for (auto it = scenes_.begin(); it != scenes_.end(); ++it)
            if (it.value() == w)
            {
                scenes_.erase(it);
                break;
            }
        for (auto it = tables_.begin(); it != tables_.end(); ++it)
            if (it.value() == w)
            {
                tables_.erase(it);
                break;
            }
        w->deleteLater();
    }
    for (int i = 0; i < count(); ++i)
        if (tabText(i) == current)
            setCurrentIndex(i);
}

void ResultsView::fillTable(QTableWidget* view, const verstak::Table& table)
{
    view->clear();
    view->setColumnCount(static_cast<int>(table.columns.size()));
    view->setRowCount(static_cast<int>(table.rows.size()));
    // Shown translated; the English stays in the header item for CSV export (machine-readable).
    for (std::size_t k = 0; k < table.columns.size(); ++k) {
        auto* header = new QTableWidgetItem(coreText(table.columns[k]));
        header->setData(kEnglishColumnRole, QString::fromStdString(table.columns[k]));
        view->setHorizontalHeaderItem(static_cast<int>(k), header);
    }
    for (std::size_t i = 0; i < table.rows.size(); ++i)
        for (std::size_t k = 0; k < table.rows[i].size() && k < table.columns.size(); ++k)
        {
            // Words without numbers ("not measured") are the core's text too; numbers pass as they are.
            const std::string& cell = table.rows[i][k];
            const bool words = std::none_of(cell.begin(), cell.end(), [](char c) { return c >= '0' && c <= '9'; });
            auto* item = new QTableWidgetItem(words ? coreText(cell) : QString::fromStdString(cell));
            if (k > 0)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            view->setItem(static_cast<int>(i), static_cast<int>(k), item);
        }
    view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view->horizontalHeader()->setStretchLastSection(true);
}

QList<QImage> ResultsView::sceneImages() const
{
    QList<QImage> images;
    for (const QString& id : sceneOrder_)
        if (VtkView* view = scenes_.value(id))
        {
            const QImage image = view->grabImage();
            if (!image.isNull())
                images << image;
        }
    return images;
}

QString ResultsView::currentTableId() const
{
    const auto* view = qobject_cast<const QTableWidget*>(currentWidget());
    return view && tables_.value(view->objectName()) == view ? view->objectName() : QString();
}

verstak::Table ResultsView::tableContents(const QString& tableId) const
{
    verstak::Table t;
    const QTableWidget* view = tables_.value(tableId);
    if (!view)
        return t;
    t.id = tableId.toStdString();
    for (int k = 0; k < view->columnCount(); ++k)
        t.columns.push_back(view->horizontalHeaderItem(k)
                                ? view->horizontalHeaderItem(k)->data(kEnglishColumnRole).toString().toStdString()
                                : std::string());
    for (int i = 0; i < view->rowCount(); ++i)
    {
        std::vector<std::string> row;
        for (int k = 0; k < view->columnCount(); ++k)
            row.push_back(view->item(i, k) ? view->item(i, k)->text().toStdString() : std::string());
        t.rows.push_back(row);
    }
    return t;
}

void ResultsView::copyTable(const QString& tableId) const
{
    const verstak::Table t = tableContents(tableId);
    auto line = [](const std::vector<std::string>& cells) {
        QStringList row;
        for (const auto& c : cells)
            row << QString::fromStdString(c);
        return row.join(QLatin1Char('\t')) + QLatin1Char('\n');
    };
    QString text = line(t.columns);
    for (const auto& row : t.rows)
        text += line(row);
    QApplication::clipboard()->setText(text);
}

bool ResultsView::exportTableCsv(const QString& tableId, const QString& path, QString* error) const
{
    if (!tables_.contains(tableId))
    {
        if (error)
            *error = tr("There is no table \"%1\".").arg(tableId);
        return false;
    }
    return verstak::writeTableCsv(tableContents(tableId), path, error);
}

void ResultsView::exportTableInteractively(const QString& tableId)
{
    if (!tables_.contains(tableId))
        return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export table"), tableId + QStringLiteral(".csv"),
                                                      tr("CSV (*.csv)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportTableCsv(tableId, path, &error))
        QMessageBox::warning(this, tr("Export table"), error);
}
