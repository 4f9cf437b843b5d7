// SPDX-License-Identifier: GPL-3.0-or-later
//
// verstak_image_check: render one registered scene and compare it with its baseline PNG.
//
//   verstak_image_check --scene plot_log_y --size 640x400 --dpr 1 --threshold 0.001
//                       --baseline tests/baselines/plot_log_y.png
//                       --output build/Testing/Temporary/plot_log_y.png
//   verstak_image_check --list
//
// Metric: both images are blurred with a 3×3 box filter (so one-pixel shifts of antialiased
// edges and glyphs do not count), then a pixel "differs" if any of its R, G, B channels
// differs by more than 24 of 255. The difference is the fraction of differing pixels, and
// the test passes if it is at most the threshold. The actual rendering is always written to
// --output; on failure a "<output>.diff.png" shows the differing pixels in red.
// Exit status: 0 pass, 1 mismatch or missing baseline, 2 bad usage or rendering failure.
#include "image_scenes.h"
#include "VtkView.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSurfaceFormat>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

constexpr int kChannelTolerance = 24;

void printLine(const QString& text) { std::fprintf(stderr, "%s\n", qPrintable(text)); }

// Opaque RGB32: an image with alpha is composited over white first, as it would be shown.
QImage opaque(const QImage& image)
{
    if (!image.hasAlphaChannel())
        return image.convertToFormat(QImage::Format_RGB32);
    QImage flat(image.size(), QImage::Format_RGB32);
    flat.fill(Qt::white);
    QPainter painter(&flat);
    painter.drawImage(0, 0, image);
    painter.end();
    return flat;
}

// 3×3 box blur of R, G, B with clamped edges, as ints (channel sums / 9).
std::vector<int> blurredChannels(const QImage& image)
{
    const int width = image.width();
    const int height = image.height();
    std::vector<int> out(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            int sum[3] = {0, 0, 0};
            for (int dy = -1; dy <= 1; ++dy) {
                const auto* line = reinterpret_cast<const QRgb*>(image.constScanLine(std::clamp(y + dy, 0, height - 1)));
                for (int dx = -1; dx <= 1; ++dx) {
                    const QRgb pixel = line[std::clamp(x + dx, 0, width - 1)];
                    sum[0] += qRed(pixel);
                    sum[1] += qGreen(pixel);
                    sum[2] += qBlue(pixel);
                }
            }
            const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
            for (int c = 0; c < 3; ++c)
                out[at + static_cast<std::size_t>(c)] = sum[c] / 9;
        }
    }
    return out;
}

// Fraction of differing pixels; `diff` gets a faded copy of `actual` with them in red.
double differingFraction(const QImage& actual, const QImage& baseline, QImage& diff)
{
    const std::vector<int> a = blurredChannels(actual);
    const std::vector<int> b = blurredChannels(baseline);
    diff = QImage(actual.size(), QImage::Format_RGB32);
    long differing = 0;
    for (int y = 0; y < actual.height(); ++y) {
        const auto* source = reinterpret_cast<const QRgb*>(actual.constScanLine(y));
        auto* target = reinterpret_cast<QRgb*>(diff.scanLine(y));
        for (int x = 0; x < actual.width(); ++x) {
            const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(actual.width()) + static_cast<std::size_t>(x)) * 3;
            int largest = 0;
            for (std::size_t c = 0; c < 3; ++c)
                largest = std::max(largest, std::abs(a[at + c] - b[at + c]));
            if (largest > kChannelTolerance) {
                ++differing;
                target[x] = qRgb(230, 0, 0);
            } else {
                const int grey = 192 + qGray(source[x]) / 4;
                target[x] = qRgb(grey, grey, grey);
            }
        }
    }
    return double(differing) / double(std::max<qint64>(1, qint64(actual.width()) * actual.height()));
}

bool parseSize(const QString& text, QSize& size)
{
    const QStringList parts = text.split(QLatin1Char('x'));
    bool okWidth = false;
    bool okHeight = false;
    if (parts.size() == 2)
        size = QSize(parts[0].toInt(&okWidth), parts[1].toInt(&okHeight));
    return okWidth && okHeight && size.width() > 0 && size.height() > 0;
}

} // namespace

int main(int argc, char** argv)
{
    // VTK scenes render through QOpenGLWidget, whose format must be set before the
    // application exists (VtkView's: OpenGL 3.2 core, no multisampling).
    QSurfaceFormat::setDefaultFormat(VtkView::defaultFormat());
    QApplication app(argc, argv);

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Render an image scene and compare it with its baseline."));
    parser.addHelpOption();
    const QCommandLineOption listOption(QStringLiteral("list"), QStringLiteral("List the registered scenes."));
    const QCommandLineOption sceneOption(QStringLiteral("scene"), QStringLiteral("Scene to render."), QStringLiteral("name"));
    const QCommandLineOption sizeOption(QStringLiteral("size"), QStringLiteral("Layout size WxH."), QStringLiteral("WxH"),
                                        QStringLiteral("640x400"));
    const QCommandLineOption dprOption(QStringLiteral("dpr"), QStringLiteral("Device pixel ratio."), QStringLiteral("ratio"),
                                       QStringLiteral("1"));
    const QCommandLineOption baselineOption(QStringLiteral("baseline"), QStringLiteral("Baseline PNG."), QStringLiteral("path"));
    const QCommandLineOption thresholdOption(QStringLiteral("threshold"),
                                             QStringLiteral("Largest accepted fraction of differing pixels."),
                                             QStringLiteral("fraction"), QStringLiteral("0.001"));
    const QCommandLineOption outputOption(QStringLiteral("output"), QStringLiteral("Where to write the rendering."),
                                          QStringLiteral("path"));
    parser.addOptions({listOption, sceneOption, sizeOption, dprOption, baselineOption, thresholdOption, outputOption});
    parser.process(app);

    if (parser.isSet(listOption)) {
        for (const auto& entry : imageScenes())
            std::printf("%s\n", entry.first.c_str());
        return 0;
    }

    const QString sceneName = parser.value(sceneOption);
    const auto scene = imageScenes().find(sceneName.toStdString());
    if (scene == imageScenes().end()) {
        printLine(QStringLiteral("image_check: unknown scene '%1' (--list shows the registered ones)").arg(sceneName));
        return 2;
    }
    QSize size;
    bool dprOk = false;
    bool thresholdOk = false;
    const double dpr = parser.value(dprOption).toDouble(&dprOk);
    const double threshold = parser.value(thresholdOption).toDouble(&thresholdOk);
    if (!parseSize(parser.value(sizeOption), size) || !dprOk || dpr <= 0 || !thresholdOk || threshold < 0 ||
        !parser.isSet(baselineOption) || !parser.isSet(outputOption)) {
        printLine(QStringLiteral("image_check: need --scene, --size WxH, --dpr > 0, --threshold ≥ 0, --baseline and --output"));
        return 2;
    }
    const QString baselinePath = parser.value(baselineOption);
    const QString outputPath = parser.value(outputOption);

    const QImage rendered = scene->second(size, dpr);
    if (rendered.isNull()) {
        printLine(QStringLiteral("image_check: scene '%1' rendered nothing").arg(sceneName));
        return 2;
    }
    QImage actual = opaque(rendered);
    actual.setDevicePixelRatio(1.0);
    QDir().mkpath(QFileInfo(outputPath).absolutePath());
    if (!actual.save(outputPath, "PNG")) {
        printLine(QStringLiteral("image_check: cannot write %1").arg(outputPath));
        return 2;
    }

    if (!QFileInfo::exists(baselinePath)) {
        printLine(QStringLiteral("image_check: FAIL: scene '%1' has no baseline %2.\n"
                                 "The rendering was written to %3. Look at it; if it is right, accept it with\n"
                                 "  cp '%3' '%2'\nand commit the baseline.")
                      .arg(sceneName, baselinePath, outputPath));
        return 1;
    }
    const QImage baseline = opaque(QImage(baselinePath));
    if (baseline.isNull()) {
        printLine(QStringLiteral("image_check: FAIL: cannot read the baseline %1").arg(baselinePath));
        return 1;
    }
    if (baseline.size() != actual.size()) {
        printLine(QStringLiteral("image_check: FAIL: scene '%1' is %2×%3 pixels but the baseline %4 is %5×%6; "
                                 "the rendering is in %7")
                      .arg(sceneName)
                      .arg(actual.width())
                      .arg(actual.height())
                      .arg(baselinePath)
                      .arg(baseline.width())
                      .arg(baseline.height())
                      .arg(outputPath));
        return 1;
    }

    QImage diff;
    const double difference = differingFraction(actual, baseline, diff);
    const QString summary = QStringLiteral("scene '%1': difference %2 (%3 % of the pixels differ after a 3×3 blur "
                                           "by more than %4/255 in a channel), threshold %5")
                                .arg(sceneName)
                                .arg(difference, 0, 'g', 4)
                                .arg(difference * 100, 0, 'f', 3)
                                .arg(kChannelTolerance)
                                .arg(threshold, 0, 'g', 4);
    if (difference <= threshold) {
        printLine(QStringLiteral("image_check: pass: ") + summary);
        return 0;
    }
    const QString diffPath = QFileInfo(outputPath).absolutePath() + QLatin1Char('/') +
                             QFileInfo(outputPath).completeBaseName() + QStringLiteral(".diff.png");
    diff.save(diffPath, "PNG");
    printLine(QStringLiteral("image_check: FAIL: %1.\nActual image: %2\nDifferences:  %3\nBaseline:     %4\n"
                             "If the change is intended, accept it with  cp '%2' '%4'")
                  .arg(summary, outputPath, diffPath, baselinePath));
    return 1;
}
