#include "MatrixEditor.h"

#include "common/output.h"

#include <QHeaderView>

MatrixEditor::MatrixEditor(Shape shape, QWidget* parent) : QTableWidget(parent), shape_(shape)
{
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    setSelectionMode(QAbstractItemView::SingleSelection);
    connect(this, &QTableWidget::itemChanged, this, [this] {
        if (!updating_)
            emit edited();
    });
}

QString MatrixEditor::cellText(const verstak::Json& cell)
{
    if (cell.is_string())
        return QString::fromStdString(cell.get<std::string>());
    if (cell.is_number())
        return QString::fromStdString(verstak::formatNumber(cell.get<double>(), 12));
    return QString::fromStdString(cell.dump());
}

void MatrixEditor::setValue(const verstak::Json& value)
{
    updating_ = true;
    std::vector<std::vector<QString>> cells;
    if (value.is_array())
    {
        for (const auto& row : value)
        {
            if (row.is_array())
            {
                std::vector<QString> r;
                for (const auto& c : row)
                    r.push_back(cellText(c));
                cells.push_back(r);
            }
            else
                cells.push_back({cellText(row)});
        }
    }
    else if (!value.is_null())
        cells.push_back({cellText(value)});

    std::size_t columns = 0;
    for (const auto& r : cells)
        columns = std::max(columns, r.size());
    setRowCount(static_cast<int>(cells.size()));
    setColumnCount(static_cast<int>(columns));
    for (std::size_t i = 0; i < cells.size(); ++i)
        for (std::size_t k = 0; k < columns; ++k)
            setItem(static_cast<int>(i), static_cast<int>(k), new QTableWidgetItem(k < cells[i].size() ? cells[i][k] : QString()));
    updating_ = false;
    fitHeight();
}

verstak::Json MatrixEditor::value() const
{
    auto cell = [this](int i, int k) -> verstak::Json {
        const QTableWidgetItem* it = item(i, k);
        const QString text = it ? it->text().trimmed() : QString();
        bool ok = false;
        const double number = text.toDouble(&ok);
        if (ok)
            return number;
        return text.toStdString();
    };
    verstak::Json out = verstak::Json::array();
    for (int i = 0; i < rowCount(); ++i)
    {
        if (shape_ == Shape::Vector)
        {
            out.push_back(cell(i, 0));
            continue;
        }
        verstak::Json row = verstak::Json::array();
        for (int k = 0; k < columnCount(); ++k)
            row.push_back(cell(i, k));
        out.push_back(std::move(row));
    }
    return out;
}

void MatrixEditor::resizeTo(int rows, int columns, const QString& fill)
{
    updating_ = true;
    const int oldRows = rowCount();
    const int oldColumns = columnCount();
    setRowCount(rows);
    setColumnCount(columns);
    for (int i = 0; i < rows; ++i)
        for (int k = 0; k < columns; ++k)
            if (i >= oldRows || k >= oldColumns || !item(i, k))
                setItem(i, k, new QTableWidgetItem(fill));
    updating_ = false;
    fitHeight();
}

void MatrixEditor::setRowLabels(const QStringList& labels)
{
    setVerticalHeaderLabels(labels);
}

void MatrixEditor::setColumnLabels(const QStringList& labels)
{
    setHorizontalHeaderLabels(labels);
}

void MatrixEditor::fitHeight()
{
    // Show every row without an inner scroll bar: these grids are small (n ≤ ~10).
    // isHidden(), not isVisible(): this runs before the editor is first shown.
    int height = horizontalHeader()->isHidden() ? 0 : horizontalHeader()->sizeHint().height();
    height += rowCount() * verticalHeader()->defaultSectionSize() + 2 * frameWidth();
    setFixedHeight(height);
}
