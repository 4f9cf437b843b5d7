#include "column/ColumnPid.h"

#include "PidScene.h"

#include <QCoreApplication>
#include <QSet>

using verstak::PidScene;
using namespace verstak::column;

namespace {

constexpr double kStageOffset = 700.0; // stage 2 is drawn this far right of stage 1

// "FT", 1, stage 2 → "FT-201".
QString stageTag(const char* letters, int number, int stage)
{
    return QStringLiteral("%1-%2%3").arg(QLatin1String(letters)).arg(stage).arg(number, 2, 10, QLatin1Char('0'));
}

struct Placement
{
    const char* letters;
    int number;
    double x, y;            ///< relative to the stage's column top-left corner
    PidScene::Mounting mounting;
};

// Field transmitters sit on their lines; controllers (panel, with the divider) beside the
// valve they move; model blocks and the fuzzy regulator in the space right of the column.
const Placement kPlacements[] = {
    {"PT", 2, -120, 30, PidScene::Mounting::Field},   {"TT", 2, -120, 85, PidScene::Mounting::Field},
    {"FT", 1, -130, 185, PidScene::Mounting::Field},  {"AT", 1, -130, 280, PidScene::Mounting::Field},
    {"TT", 1, -120, 390, PidScene::Mounting::Field},   {"PC", 1, -110, 455, PidScene::Mounting::Panel},
    {"PT", 1, -30, 605, PidScene::Mounting::Field},   {"FT", 8, -170, 575, PidScene::Mounting::Field},
    {"FC", 3, 150, 5, PidScene::Mounting::Panel},     {"FT", 3, 190, 105, PidScene::Mounting::Field},
    {"LT", 3, 420, -30, PidScene::Mounting::Field},   {"LC", 3, 420, 20, PidScene::Mounting::Panel},
    {"PC", 2, 380, -160, PidScene::Mounting::Panel},  {"FC", 4, 380, 100, PidScene::Mounting::Panel},
    {"FT", 4, 300, 205, PidScene::Mounting::Field},   {"AT", 5, 450, 205, PidScene::Mounting::Field},
    {"FY", 3, 150, 300, PidScene::Mounting::Panel},   {"FY", 4, 290, 300, PidScene::Mounting::Panel},
    {"XY", 4, 430, 300, PidScene::Mounting::Panel},   {"FY", 9, 150, 360, PidScene::Mounting::Panel},
    {"PY", 1, 290, 360, PidScene::Mounting::Panel},   {"XC", 5, 430, 360, PidScene::Mounting::Panel},
    {"AC", 6, 430, 420, PidScene::Mounting::Panel},   {"LT", 1, 150, 470, PidScene::Mounting::Field},
    {"FI", 9, 150, 420, PidScene::Mounting::Field},   {"LC", 1, 220, 550, PidScene::Mounting::Panel},
    {"FT", 7, 320, 650, PidScene::Mounting::Field},   {"AT", 6, 440, 650, PidScene::Mounting::Field},
};

// Dashed signal lines: transmitter → controller → its valve (relative coordinates).
struct SignalPath
{
    const char* fromLetters;
    int fromNumber;
    const char* toLetters;
    int toNumber;
    double valveX, valveY;
};
const SignalPath kSignals[] = {
    {"PT", 1, "PC", 1, -110, 513}, {"FT", 3, "FC", 3, 150, 60}, {"FT", 4, "FC", 4, 360, 150},
    {"LT", 1, "LC", 1, 220, 600},  {"PT", 2, "PC", 2, 380, -100},
};

void drawStage(PidScene& scene, int stage, double ox)
{
    auto at = [ox](double x, double y) { return QPointF(ox + x, y); };
    const QString k = QString::number(stage);
    scene.addText(at(-180, -200), stage == 1 ? QCoreApplication::translate("ColumnPid", "Stage 1: MEA overhead, DEA + TEA to stage 2")
                                             : QCoreApplication::translate("ColumnPid", "Stage 2: DEA overhead, TEA bottoms"), true);
    scene.addColumn(QRectF(ox, 0, 70, 440), QStringLiteral("K-%1").arg(k));
    // Overhead: vapour to the condenser, condensate to the drum, the drum to vacuum.
    scene.addPipe({at(35, 0), at(35, -70), at(160, -70)});
    scene.addCondenser(at(200, -70), QStringLiteral("T-%1").arg(stage * 10 + 1));
    scene.addPipe({at(240, -70), at(300, -70), at(300, -20)});
    scene.addDrum(QRectF(ox + 250, -20, 100, 36), QStringLiteral("E-%1").arg(k));
    scene.addPipe({at(340, -20), at(340, -100), at(460, -100)});
    scene.addValve(at(380, -100), QString());
    scene.addText(at(465, -108), QCoreApplication::translate("ColumnPid", "to vacuum"));
    // Reflux pump: reflux back to the top, distillate to product.
    scene.addPipe({at(300, 16), at(300, 47)});
    scene.addPump(at(300, 60), QStringLiteral("H-%1").arg(stage * 10 + 1));
    scene.addPipe({at(287, 60), at(70, 60)});
    scene.addValve(at(150, 60), QString());
    scene.addPipe({at(300, 73), at(300, 150), at(470, 150)});
    scene.addValve(at(360, 150), QString());
    scene.addText(at(475, 142), stage == 1 ? QCoreApplication::translate("ColumnPid", "MEA") : QCoreApplication::translate("ColumnPid", "DEA"), true);
    // Feed: from synthesis (stage 1) or stage 1's bottoms (stage 2, drawn by stage 1).
    if (stage == 1) {
        scene.addPipe({at(-180, 230), at(0, 230)});
        scene.addText(at(-185, 205), QCoreApplication::translate("ColumnPid", "feed"));
    }
    // Bottom: reboiler with its steam jacket, vapour back to the column, bottoms pump.
    scene.addPipe({at(35, 440), at(35, 500)});
    scene.addReboiler(at(35, 520), QStringLiteral("T-%1").arg(stage * 10 + 2));
    scene.addPipe({at(80, 510), at(110, 510), at(110, 400), at(70, 400)});
    scene.addPipe({at(-200, 513), at(-18, 513)});
    scene.addValve(at(-110, 513), QString());
    scene.addText(at(-205, 490), QCoreApplication::translate("ColumnPid", "steam"));
    scene.addPipe({at(-18, 527), at(-60, 527), at(-60, 545)});
    scene.addPipe({at(35, 540), at(35, 600), at(127, 600)});
    scene.addPump(at(140, 600), QStringLiteral("H-%1").arg(stage * 10 + 2));
    scene.addValve(at(220, 600), QString());
    if (stage == 1) {
        // Stage 1 bottoms are stage 2's feed.
        scene.addPipe({at(153, 600), at(560, 600), at(560, 230), at(kStageOffset, 230)});
    } else {
        scene.addPipe({at(153, 600), at(470, 600)});
        scene.addText(at(475, 592), QCoreApplication::translate("ColumnPid", "TEA"), true);
    }
}

} // namespace

QHash<QString, QString> buildColumnPid(PidScene& scene, const std::vector<TagInfo>& tags, const std::vector<LoopState>& loops)
{
    scene.clear();
    QHash<QString, const TagInfo*> byName;
    for (const TagInfo& info : tags)
        byName.insert(QString::fromStdString(info.tag), &info);
    QSet<QString> loopTags;
    for (const LoopState& loop : loops)
        loopTags.insert(QString::fromStdString(loop.tag));

    QHash<QString, QString> shows;
    QSet<QString> placedValueTags;
    // A bubble for `tag`: itself if it is a tag, or a controller showing its output.
    auto place = [&](const QString& tag, QPointF position, PidScene::Mounting mounting) {
        QString valueTag = byName.contains(tag) ? tag : tag + QStringLiteral(".OP");
        if (!byName.contains(valueTag) && !loopTags.contains(tag))
            return false;
        const TagInfo* info = byName.value(valueTag);
        scene.addInstrument(tag, position, mounting, info ? QString::fromStdString(info->unit) : QString(),
                            info ? QString::fromStdString(info->description) : QString());
        shows.insert(tag, info ? valueTag : QString());
        placedValueTags.insert(valueTag);
        placedValueTags.insert(tag + QStringLiteral(".SP")); // shown on the faceplate
        placedValueTags.insert(tag + QStringLiteral(".OP"));
        return true;
    };

    for (int stage = 1; stage <= 2; ++stage) {
        const double ox = (stage - 1) * kStageOffset;
        drawStage(scene, stage, ox);
        for (const Placement& p : kPlacements) {
            // Stage 2's feed instruments sit on the line coming from stage 1.
            const bool feed2 = stage == 2 && (p.letters == std::string("FT") || p.letters == std::string("AT")) && p.number == 1;
            const QPointF position(ox + (feed2 ? -115.0 : p.x), p.y);
            place(stageTag(p.letters, p.number, stage), position, p.mounting);
        }
        for (const SignalPath& s : kSignals) {
            const QString from = stageTag(s.fromLetters, s.fromNumber, stage);
            const QString to = stageTag(s.toLetters, s.toNumber, stage);
            if (!scene.hasInstrument(from) || !scene.hasInstrument(to))
                continue;
            scene.addPipe({scene.instrumentPosition(from), scene.instrumentPosition(to)}, PidScene::Line::Signal, false);
            scene.addPipe({scene.instrumentPosition(to), QPointF(ox + s.valveX, s.valveY - 18)}, PidScene::Line::Signal, true);
        }
    }
    // Everything else of the tag list (true values, duty, purities...): a row under each
    // stage, in the core's order, so that nothing is left off the drawing.
    int column[2] = {0, 0};
    for (const TagInfo& info : tags) {
        const QString tag = QString::fromStdString(info.tag);
        if (placedValueTags.contains(tag) || tag.contains(QLatin1Char('.')))
            continue;
        const int dash = tag.indexOf(QLatin1Char('-'));
        const int stage = dash >= 0 && tag.mid(dash + 1, 1) == QLatin1String("2") ? 1 : 0;
        const int slot = column[stage]++;
        place(tag, QPointF(stage * kStageOffset - 150 + (slot % 5) * 135, 730 + (slot / 5) * 50), PidScene::Mounting::Field);
    }
    scene.zoomToFit();
    return shows;
}
