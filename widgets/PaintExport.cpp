// SPDX-License-Identifier: GPL-3.0-or-later
#include "PaintExport.h"

#include "PlotView.h"

#include <QBuffer>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QImageWriter>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSpinBox>
#include <QSvgGenerator>
#include <QVBoxLayout>

#include <optional>

// User-visible strings keep the PlotView translation context they have always had.

namespace verstak {

QFont plotFont(int pixelSize, QFont::Weight weight)
{
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setStyleHint(QFont::SansSerif);
    font.setPixelSize(pixelSize);
    font.setWeight(weight);
    return font;
}

QSize layoutSizeFromMm(QSizeF mm)
{
    return {qRound(mm.width() / kMmPerInch * kLayoutDpi), qRound(mm.height() / kMmPerInch * kLayoutDpi)};
}

QSizeF pageSizeMm(QSizeF size, PageUnit unit)
{
    return unit == PageUnit::Millimetre ? size : size / kLayoutDpi * kMmPerInch;
}

bool writePngFile(QImage image, double scale, const QString& path, QString* error)
{
    if (image.isNull()) {
        if (error)
            *error = PlotView::tr("Cannot render a %1×%2 image").arg(image.width()).arg(image.height());
        return false;
    }
    const int dotsPerMetre = qRound(kLayoutDpi * scale / kMmPerInch * 1000.0);
    image.setDotsPerMeterX(dotsPerMetre);
    image.setDotsPerMeterY(dotsPerMetre);
    image.setDevicePixelRatio(1.0);
    QImageWriter writer(path, "png");
    if (!writer.write(image)) {
        if (error)
            *error = PlotView::tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), writer.errorString());
        return false;
    }
    return true;
}

bool writeSvgFile(const QString& path, QSize layoutSize, const QString& title,
                  const std::function<bool(QPaintDevice*)>& paint, QString* error)
{
    if (layoutSize.isEmpty()) {
        if (error)
            *error = PlotView::tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), PlotView::tr("rendering failed"));
        return false;
    }
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(layoutSize);
    generator.setViewBox(QRect(QPoint(0, 0), layoutSize));
    generator.setResolution(int(kLayoutDpi));
    generator.setTitle(title);
    generator.setDescription(PlotView::tr("Created by Verstak %1").arg(QStringLiteral(VERSTAK_VERSION)));
    if (!paint(&generator)) {
        if (error)
            *error = PlotView::tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), PlotView::tr("rendering failed"));
        return false;
    }
    // QSvgGenerator gives the size in mm, which viewers convert back with different DPIs
    // (Qt: 90, browsers: 96); plain pixel units make the intrinsic size the layout size.
    static const QRegularExpression sizeInMm(QStringLiteral("<svg([^>]*?) width=\"[0-9.]+mm\" height=\"[0-9.]+mm\""));
    QString text = QString::fromUtf8(buffer.data());
    text.replace(sizeInMm, QStringLiteral("<svg\\1 width=\"%1\" height=\"%2\"").arg(layoutSize.width()).arg(layoutSize.height()));
    const QByteArray svg = text.toUtf8();
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(svg) != svg.size() || !file.commit()) {
        if (error)
            *error = PlotView::tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
        return false;
    }
    return true;
}

bool writePdfFile(const QString& path, QSizeF pageMm, const QString& title,
                  const std::function<bool(QPaintDevice*, QSize)>& paint, QString* error)
{
    const QSize layoutSize = layoutSizeFromMm(pageMm);
    if (layoutSize.isEmpty()) {
        if (error)
            *error = PlotView::tr("Invalid PDF page size %1×%2 mm").arg(pageMm.width()).arg(pageMm.height());
        return false;
    }
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        if (error)
            *error = PlotView::tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
        return false;
    }
    bool painted = false;
    {
        // At 96 dpi one device unit is one layout pixel, so the PDF shows exactly the
        // layout a PNG of the same size has, as vectors.
        QPdfWriter writer(&file);
        writer.setResolution(int(kLayoutDpi));
        writer.setCreator(PlotView::tr("Verstak %1").arg(QStringLiteral(VERSTAK_VERSION)));
        writer.setTitle(title);
        const bool landscape = pageMm.width() > pageMm.height();
        const QSizeF portraitMm = landscape ? pageMm.transposed() : pageMm;
        writer.setPageLayout(QPageLayout(QPageSize(portraitMm, QPageSize::Millimeter, QString(), QPageSize::ExactMatch),
                                         landscape ? QPageLayout::Landscape : QPageLayout::Portrait,
                                         QMarginsF(0, 0, 0, 0)));
        painted = paint(&writer, layoutSize);
    }
    file.close();
    if (!painted || file.error() != QFileDevice::NoError) {
        if (error)
            *error = PlotView::tr("Cannot write %1: %2")
                         .arg(QDir::toNativeSeparators(path), painted ? file.errorString() : PlotView::tr("rendering failed"));
        return false;
    }
    return true;
}

QImage renderPicture(QSize layoutSize, double devicePixelRatio, const PaintPicture& paint)
{
    if (!(devicePixelRatio > 0))
        devicePixelRatio = 1.0;
    if (layoutSize.isEmpty())
        return {};
    QImage image(qRound(layoutSize.width() * devicePixelRatio), qRound(layoutSize.height() * devicePixelRatio),
                 QImage::Format_RGB32);
    if (image.isNull())
        return {};
    QPainter painter(&image);
    painter.scale(devicePixelRatio, devicePixelRatio);
    paint(painter, layoutSize);
    painter.end();
    image.setDevicePixelRatio(devicePixelRatio);
    return image;
}

bool writePicturePng(const QString& path, QSize layoutSize, double scale, const PaintPicture& paint, QString* error)
{
    QImage image = renderPicture(layoutSize, scale, paint);
    if (image.isNull()) {
        if (error)
            *error = PlotView::tr("Cannot render a %1×%2 image").arg(layoutSize.width()).arg(layoutSize.height());
        return false;
    }
    return writePngFile(std::move(image), scale, path, error);
}

namespace {
/// `paint` on an export device (SVG generator, PDF writer); false if it cannot be painted on.
bool paintOn(QPaintDevice* device, QSize layoutSize, const PaintPicture& paint)
{
    QPainter painter;
    if (!painter.begin(device))
        return false;
    paint(painter, layoutSize);
    return painter.end();
}
} // namespace

bool writePictureSvg(const QString& path, QSize layoutSize, const QString& title, const PaintPicture& paint,
                     QString* error)
{
    return writeSvgFile(
        path, layoutSize, title, [&](QPaintDevice* device) { return paintOn(device, layoutSize, paint); }, error);
}

bool writePicturePdf(const QString& path, QSizeF pageMm, const QString& title, const PaintPicture& paint,
                     QString* error)
{
    return writePdfFile(
        path, pageMm, title, [&](QPaintDevice* device, QSize layoutSize) { return paintOn(device, layoutSize, paint); },
        error);
}

namespace {
QString& exportDirectory()
{
    static QString directory = QDir::homePath();
    return directory;
}
} // namespace

QString lastExportDirectory() { return exportDirectory(); }

void rememberExportDirectory(const QString& filePath) { exportDirectory() = QFileInfo(filePath).absolutePath(); }

namespace {

struct ImageExportRequest
{
    QString path;
    QString format; // "png", "svg" or "pdf"
    QSizeF size;    // in millimetres or layout pixels
    bool millimetres = false;
    double dpi = kLayoutDpi;
    QSize layoutSize() const { return millimetres ? layoutSizeFromMm(size) : size.toSize(); }
};


std::optional<ImageExportRequest> askForImageExport(QWidget* parent, QSize currentSize, const QString& stem)
{
    QDialog dialog(parent);
    dialog.setWindowTitle(PlotView::tr("Export image"));

    auto* pathEdit = new QLineEdit(QDir(lastExportDirectory()).filePath(stem + QStringLiteral(".png")));
    pathEdit->setMinimumWidth(320);
    auto* browseButton = new QPushButton(PlotView::tr("Browse…"));
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(pathEdit, 1);
    pathRow->addWidget(browseButton);

    auto* formatBox = new QComboBox;
    formatBox->addItem(PlotView::tr("PNG image"), QStringLiteral("png"));
    formatBox->addItem(PlotView::tr("SVG vector image"), QStringLiteral("svg"));
    formatBox->addItem(PlotView::tr("PDF document"), QStringLiteral("pdf"));

    auto makeSizeBox = [](double value) {
        auto* box = new QDoubleSpinBox;
        box->setRange(10, 20000);
        box->setDecimals(0);
        box->setValue(value);
        return box;
    };
    auto* widthBox = makeSizeBox(currentSize.width());
    auto* heightBox = makeSizeBox(currentSize.height());
    auto* unitBox = new QComboBox;
    unitBox->addItem(PlotView::tr("px"));
    unitBox->addItem(PlotView::tr("mm"));
    auto* sizeRow = new QHBoxLayout;
    sizeRow->addWidget(widthBox);
    sizeRow->addWidget(new QLabel(QStringLiteral("×")));
    sizeRow->addWidget(heightBox);
    sizeRow->addWidget(unitBox);

    auto* dpiBox = new QSpinBox;
    dpiBox->setRange(48, 1200);
    dpiBox->setValue(int(kLayoutDpi));
    dpiBox->setSuffix(PlotView::tr(" dpi"));
    dpiBox->setToolTip(PlotView::tr("Pixels per inch of the PNG; 96 dpi is the size on screen"));
    auto* resultLabel = new QLabel;

    auto* form = new QFormLayout;
    form->addRow(PlotView::tr("File:"), pathRow);
    form->addRow(PlotView::tr("Format:"), formatBox);
    form->addRow(PlotView::tr("Size:"), sizeRow);
    form->addRow(PlotView::tr("Resolution:"), dpiBox);
    form->addRow(QString(), resultLabel);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    auto* layout = new QVBoxLayout(&dialog);
    layout->addLayout(form);
    layout->addWidget(buttons);

    auto isMm = [unitBox] { return unitBox->currentIndex() == 1; };
    auto format = [formatBox] { return formatBox->currentData().toString(); };
    auto inches = [&] {
        const QSizeF size(widthBox->value(), heightBox->value());
        return isMm() ? size / kMmPerInch : size / kLayoutDpi;
    };
    auto updateResult = [&] {
        dpiBox->setEnabled(format() == QLatin1String("png"));
        const QSizeF in = inches();
        if (format() == QLatin1String("png"))
            resultLabel->setText(PlotView::tr("%1 × %2 pixels")
                                     .arg(qRound(in.width() * dpiBox->value()))
                                     .arg(qRound(in.height() * dpiBox->value())));
        else
            resultLabel->setText(PlotView::tr("%1 × %2 mm")
                                     .arg(in.width() * kMmPerInch, 0, 'f', 1)
                                     .arg(in.height() * kMmPerInch, 0, 'f', 1));
    };
    QObject::connect(formatBox, &QComboBox::currentIndexChanged, &dialog, [&] {
        QFileInfo info(pathEdit->text());
        pathEdit->setText(QDir(info.path()).filePath(info.completeBaseName() + QLatin1Char('.') + format()));
        updateResult();
    });
    QObject::connect(unitBox, &QComboBox::currentIndexChanged, &dialog, [&] {
        // Keep the physical size when switching units.
        const double factor = isMm() ? kMmPerInch / kLayoutDpi : kLayoutDpi / kMmPerInch;
        widthBox->setDecimals(isMm() ? 1 : 0);
        heightBox->setDecimals(isMm() ? 1 : 0);
        widthBox->setValue(widthBox->value() * factor);
        heightBox->setValue(heightBox->value() * factor);
        updateResult();
    });
    for (QDoubleSpinBox* box : {widthBox, heightBox})
        QObject::connect(box, &QDoubleSpinBox::valueChanged, &dialog, updateResult);
    QObject::connect(dpiBox, &QSpinBox::valueChanged, &dialog, updateResult);
    QObject::connect(browseButton, &QPushButton::clicked, &dialog, [&] {
        const QString filters = PlotView::tr("PNG image (*.png);;SVG vector image (*.svg);;PDF document (*.pdf)");
        QString selectedFilter = filters.split(QStringLiteral(";;")).value(formatBox->currentIndex());
        const QString chosen = QFileDialog::getSaveFileName(&dialog, PlotView::tr("Export image"), pathEdit->text(),
                                                            filters, &selectedFilter);
        if (chosen.isEmpty())
            return;
        pathEdit->setText(chosen);
        const int index = formatBox->findData(QFileInfo(chosen).suffix().toLower());
        if (index >= 0) {
            const QSignalBlocker blocker(formatBox);
            formatBox->setCurrentIndex(index);
        }
        updateResult();
    });
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    updateResult();

    if (dialog.exec() != QDialog::Accepted || pathEdit->text().trimmed().isEmpty())
        return std::nullopt;
    ImageExportRequest request;
    request.path = pathEdit->text().trimmed();
    request.format = format();
    request.size = QSizeF(widthBox->value(), heightBox->value());
    request.millimetres = isMm();
    request.dpi = dpiBox->value();
    return request;
}


} // namespace

void exportImageWithDialog(QWidget* parent, QSize currentSize, const QString& stem, const ImageWriters& writers)
{
    const std::optional<ImageExportRequest> request = askForImageExport(parent, currentSize, stem);
    if (!request)
        return;
    QString error;
    bool written = false;
    if (request->format == QLatin1String("svg"))
        written = writers.svg(request->path, request->layoutSize(), &error);
    else if (request->format == QLatin1String("pdf"))
        written = writers.pdf(request->path, request->size, request->millimetres ? PageUnit::Millimetre : PageUnit::Pixel,
                              &error);
    else
        written = writers.png(request->path, request->layoutSize(), request->dpi / kLayoutDpi, &error);
    if (written)
        rememberExportDirectory(request->path);
    else
        QMessageBox::warning(parent, PlotView::tr("Export image"), error);
}

void exportPictureWithDialog(QWidget* parent, QSize currentSize, const QString& stem, const QString& title,
                             const PaintPicture& paint)
{
    exportImageWithDialog(parent, currentSize, stem,
                          {[&](const QString& path, QSize layout, double scale, QString* error) {
                               return writePicturePng(path, layout, scale, paint, error);
                           },
                           [&](const QString& path, QSize layout, QString* error) {
                               return writePictureSvg(path, layout, title, paint, error);
                           },
                           [&](const QString& path, QSizeF page, PageUnit unit, QString* error) {
                               return writePicturePdf(path, pageSizeMm(page, unit), title, paint, error);
                           }});
}

void exportCsvWithDialog(QWidget* parent, const QString& title, const QString& stem,
                         const std::function<bool(const QString&, QString*)>& write)
{
    const QString path = QFileDialog::getSaveFileName(parent, title,
                                                      QDir(lastExportDirectory()).filePath(stem + QStringLiteral(".csv")),
                                                      PlotView::tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    QString error;
    if (write(path, &error))
        rememberExportDirectory(path);
    else
        QMessageBox::warning(parent, title, error);
}

} // namespace verstak
