// SPDX-License-Identifier: GPL-3.0-or-later
//
// Painting a widget's picture into image and vector files, shared by every view that
// exports what it draws (PlotView, GanttView, HeatMapView): one PNG writer, one SVG writer,
// one PDF writer, the common export dialog, and the pixel-sized fonts and palette of all
// plots. A view that draws itself with a QPainter at any layout size passes that drawing
// as a PaintPicture and gets its image and all three exports from here.
//
// Sizes: a "layout size" is in logical pixels of 1/96 inch; fonts are pixel-sized, so a
// picture looks the same on screen, in a PNG, an SVG or a PDF of the same layout size.
#pragma once

#include <QFont>
#include <QImage>
#include <QRgb>
#include <QSize>
#include <QSizeF>
#include <QString>

#include <array>
#include <functional>

class QPainter;
class QPaintDevice;
class QWidget;

namespace verstak {

inline constexpr double kLayoutDpi = 96.0; ///< a layout pixel is 1/96 inch (CSS pixel)
inline constexpr double kMmPerInch = 25.4;

/// Colour-blind-friendly, print-safe categorical palette (Tableau 10 order).
inline constexpr std::array<QRgb, 10> kPlotPalette = {0x1f77b4, 0xd62728, 0x2ca02c, 0xff7f0e, 0x9467bd,
                                                      0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};

/// A pixel-sized font of a fixed family: the layout is then independent of the screen's
/// DPI, and exports and image baselines are reproducible.
QFont plotFont(int pixelSize, QFont::Weight weight = QFont::Normal);

/// Write `image` (rendered at `scale` × the layout size) as PNG tagged with its DPI.
bool writePngFile(QImage image, double scale, const QString& path, QString* error = nullptr);

/// Write an SVG of `layoutSize` whose intrinsic size is that many pixels; `paint` draws on
/// the generator (begin/end its own painter) and returns false if it could not.
bool writeSvgFile(const QString& path, QSize layoutSize, const QString& title,
                  const std::function<bool(QPaintDevice*)>& paint, QString* error = nullptr);

/// Write a one-page vector PDF of exactly `pageMm`; `paint` draws on the writer (96 dpi, so
/// one device unit is one layout pixel) at the layout size it is given.
bool writePdfFile(const QString& path, QSizeF pageMm, const QString& title,
                  const std::function<bool(QPaintDevice*, QSize layoutSize)>& paint, QString* error = nullptr);

/// Layout pixels of a size given in millimetres.
QSize layoutSizeFromMm(QSizeF mm);

enum class PageUnit { Millimetre, Pixel };
/// A page size in millimetres from a size in `unit`.
QSizeF pageSizeMm(QSizeF size, PageUnit unit);

/// One writer per image format, for the interactive export of a view.
struct ImageWriters
{
    std::function<bool(const QString& path, QSize layoutSize, double scale, QString* error)> png;
    std::function<bool(const QString& path, QSize layoutSize, QString* error)> svg;
    std::function<bool(const QString& path, QSizeF size, PageUnit unit, QString* error)> pdf;
};

/// A view's whole picture drawn at `layoutSize` (logical pixels), as for an export: no
/// hover marks, nothing that depends on the widget being shown.
using PaintPicture = std::function<void(QPainter& painter, QSize layoutSize)>;

/// `paint` rendered into an RGB32 image of layoutSize × devicePixelRatio pixels, tagged
/// with that ratio (a ratio ≤ 0 counts as 1); a null image if the size is empty or the
/// image cannot be allocated.
QImage renderPicture(QSize layoutSize, double devicePixelRatio, const PaintPicture& paint);
/// PNG of the picture at `scale` × layoutSize pixels; "Cannot render a W×H image" if it is
/// too large to allocate.
bool writePicturePng(const QString& path, QSize layoutSize, double scale, const PaintPicture& paint,
                     QString* error = nullptr);
bool writePictureSvg(const QString& path, QSize layoutSize, const QString& title, const PaintPicture& paint,
                     QString* error = nullptr);
bool writePicturePdf(const QString& path, QSizeF pageMm, const QString& title, const PaintPicture& paint,
                     QString* error = nullptr);

/// The export dialog (file, format, size in px or mm, PNG resolution; a size is the
/// picture's physical size, px are 1/96 inch), then the writer of the chosen format.
/// Failures are shown in a message box; the folder is remembered for the next export.
void exportImageWithDialog(QWidget* parent, QSize currentSize, const QString& stem, const ImageWriters& writers);

/// The export dialog for a picture: writePicturePng/Svg/Pdf of the chosen format.
void exportPictureWithDialog(QWidget* parent, QSize currentSize, const QString& stem, const QString& title,
                             const PaintPicture& paint);

/// A save dialog for `stem`.csv, then `write`; failures are shown in a message box.
void exportCsvWithDialog(QWidget* parent, const QString& title, const QString& stem,
                         const std::function<bool(const QString& path, QString* error)>& write);

/// Where the last export went, so the next file dialog opens there (for this session).
QString lastExportDirectory();
void rememberExportDirectory(const QString& filePath);

} // namespace verstak
