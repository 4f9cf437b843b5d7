#include "lamps/PhotonBandShading.h"

#include "PlotView.h"
#include "lamps/photon.h"

#include <QCoreApplication>
#include <qcustomplot.h>

void shadePhotonBands(verstak::PlotView* plot)
{
    if (!plot)
        return;
    QCustomPlot* canvas = plot->customPlot();
    const QString layerName = QStringLiteral("photon_bands");
    QCPLayer* layer = canvas->layer(layerName);
    if (!layer)
    {
        canvas->addLayer(layerName, canvas->layer(QStringLiteral("background")), QCustomPlot::limAbove);
        layer = canvas->layer(layerName);
    }
    for (int i = canvas->itemCount() - 1; i >= 0; --i)
        if (canvas->item(i)->layer() == layer)
            canvas->removeItem(i);

    static const char* const colours[4] = {"#3b6fd8", "#2e9e44", "#d8403b", "#8c2d2d"};
    static const char* const labels[4] = {QT_TRANSLATE_NOOP("PhotonBandShading", "blue"),
                                          QT_TRANSLATE_NOOP("PhotonBandShading", "green"),
                                          QT_TRANSLATE_NOOP("PhotonBandShading", "red"),
                                          QT_TRANSLATE_NOOP("PhotonBandShading", "far-red")};
    const auto& bands = verstak::lamps::photonBands();
    for (std::size_t b = 0; b < bands.size(); ++b)
    {
        QColor colour(QLatin1String(colours[b]));
        auto* rect = new QCPItemRect(canvas);
        rect->setLayer(layer);
        rect->setSelectable(false);
        for (QCPItemPosition* corner : {rect->topLeft, rect->bottomRight})
        {
            corner->setTypeX(QCPItemPosition::ptPlotCoords); // wavelength
            corner->setTypeY(QCPItemPosition::ptAxisRectRatio); // the plot's full height
        }
        rect->topLeft->setCoords(bands[b].fromNm, 0.0);
        rect->bottomRight->setCoords(bands[b].toNm, 1.0);
        rect->setPen(Qt::NoPen);
        QColor fill = colour;
        fill.setAlpha(34);
        rect->setBrush(fill);

        auto* text = new QCPItemText(canvas);
        text->setLayer(layer);
        text->setSelectable(false);
        text->position->setTypeX(QCPItemPosition::ptPlotCoords);
        text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
        // At the foot of the band: the legend sits at the top right, over the red bands.
        text->position->setCoords(0.5 * (bands[b].fromNm + bands[b].toNm), 1.0);
        text->setPositionAlignment(Qt::AlignHCenter | Qt::AlignBottom);
        text->setPadding(QMargins(3, 1, 3, 1));
        text->setBrush(QColor(255, 255, 255, 190));
        text->setColor(colour.darker(130));
        text->setText(QCoreApplication::translate("PhotonBandShading", labels[b]));
    }
    canvas->replot();
}
