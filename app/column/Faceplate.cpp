#include "column/Faceplate.h"

#include "TrendView.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include <cmath>

using namespace verstak::column;

namespace {

QString number(double value)
{
    return std::isfinite(value) ? QString::number(value, 'g', 5) : QStringLiteral("—");
}

QDoubleSpinBox* valueEditor(QWidget* parent, int decimals = 5)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(-1e6, 1e6);
    box->setDecimals(decimals);
    box->setKeyboardTracking(false);
    box->setAccelerated(true);
    return box;
}

int indexOf(const std::vector<TagInfo>& tags, const QString& tag)
{
    for (std::size_t i = 0; i < tags.size(); ++i)
        if (QString::fromStdString(tags[i].tag) == tag)
            return int(i);
    return -1;
}

} // namespace

Faceplate::Faceplate(QWidget* parent) : QGroupBox(tr("Faceplate"), parent)
{
    description_ = new QLabel(tr("Click an instrument on the P&ID."), this);
    description_->setWordWrap(true);
    pv_ = new QLabel(this);
    pv_->setStyleSheet(QStringLiteral("font-size: 15px; font-weight: 600;"));
    limits_ = new QLabel(this);
    spNow_ = new QLabel(this);
    opNow_ = new QLabel(this);

    loopEditors_ = new QWidget(this);
    auto* grid = new QGridLayout(loopEditors_);
    grid->setContentsMargins(0, 0, 0, 0);
    mode_ = new QComboBox(loopEditors_);
    mode_->addItem(tr("Manual"), int(LoopMode::Manual));
    mode_->addItem(tr("Auto"), int(LoopMode::Auto));
    mode_->addItem(tr("Cascade"), int(LoopMode::Cascade));
    sp_ = valueEditor(loopEditors_);
    applySp_ = new QPushButton(tr("Set SP"), loopEditors_);
    op_ = valueEditor(loopEditors_, 3);
    applyOp_ = new QPushButton(tr("Set OP"), loopEditors_);
    kp_ = valueEditor(loopEditors_, 4);
    kp_->setRange(0, 1e4);
    ti_ = valueEditor(loopEditors_, 1);
    ti_->setRange(0, 1e6);
    ti_->setSuffix(tr(" s"));
    td_ = valueEditor(loopEditors_, 1);
    td_->setRange(0, 1e6);
    td_->setSuffix(tr(" s"));
    applyTuning_ = new QPushButton(tr("Set tuning"), loopEditors_);
    comment_ = new QLineEdit(loopEditors_);
    comment_->setPlaceholderText(tr("Comment for the decision journal (optional)"));
    int row = 0;
    grid->addWidget(new QLabel(tr("Mode"), loopEditors_), row, 0);
    grid->addWidget(mode_, row++, 1, 1, 2);
    grid->addWidget(new QLabel(tr("SP"), loopEditors_), row, 0);
    grid->addWidget(sp_, row, 1);
    grid->addWidget(applySp_, row++, 2);
    grid->addWidget(new QLabel(tr("OP"), loopEditors_), row, 0);
    grid->addWidget(op_, row, 1);
    grid->addWidget(applyOp_, row++, 2);
    auto* tuning = new QHBoxLayout;
    tuning->addWidget(new QLabel(tr("Kp"), loopEditors_));
    tuning->addWidget(kp_);
    tuning->addWidget(new QLabel(tr("Ti"), loopEditors_));
    tuning->addWidget(ti_);
    tuning->addWidget(new QLabel(tr("Td"), loopEditors_));
    tuning->addWidget(td_);
    grid->addLayout(tuning, row, 0, 1, 2);
    grid->addWidget(applyTuning_, row++, 2);
    grid->addWidget(comment_, row++, 0, 1, 3);
    loopEditors_->setVisible(false);

    trend_ = new verstak::TrendView(this);
    trend_->setMinimumHeight(180);
    trend_->setTimeWindow(3600);

    auto* form = new QFormLayout;
    form->addRow(tr("PV"), pv_);
    form->addRow(tr("SP"), spNow_);
    form->addRow(tr("OP"), opNow_);
    form->addRow(tr("Limits"), limits_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(description_);
    layout->addLayout(form);
    layout->addWidget(loopEditors_);
    layout->addWidget(trend_, 1);

    auto base = [this] {
        LoopCommand c;
        c.loop = loop_.toStdString();
        c.user = qEnvironmentVariable("USER", tr("operator"));
        c.comment = comment_->text().trimmed();
        return c;
    };
    connect(mode_, &QComboBox::activated, this, [this, base](int index) {
        const LoopState* loop = currentLoop();
        if (updating_ || !loop)
            return;
        LoopCommand c = base();
        c.kind = LoopCommand::Kind::Mode;
        c.mode = LoopMode(mode_->itemData(index).toInt());
        c.oldValue = QString::fromStdString(loopModeId(loop->mode));
        c.newValue = QString::fromStdString(loopModeId(c.mode));
        if (c.mode != loop->mode)
            emitCommand(c);
    });
    connect(applySp_, &QPushButton::clicked, this, [this, base] {
        const LoopState* loop = currentLoop();
        if (!loop)
            return;
        LoopCommand c = base();
        c.kind = LoopCommand::Kind::Setpoint;
        c.value = sp_->value();
        c.oldValue = number(loop->sp);
        c.newValue = number(c.value);
        emitCommand(c);
    });
    connect(applyOp_, &QPushButton::clicked, this, [this, base] {
        const LoopState* loop = currentLoop();
        if (!loop)
            return;
        LoopCommand c = base();
        c.kind = LoopCommand::Kind::Output;
        c.value = op_->value();
        c.oldValue = number(loop->op);
        c.newValue = number(c.value);
        emitCommand(c);
    });
    connect(applyTuning_, &QPushButton::clicked, this, [this, base] {
        const LoopState* loop = currentLoop();
        if (!loop)
            return;
        LoopCommand c = base();
        c.kind = LoopCommand::Kind::Tuning;
        c.kp = kp_->value();
        c.ti_s = ti_->value();
        c.td_s = td_->value();
        c.oldValue = QStringLiteral("Kp=%1 Ti=%2 Td=%3").arg(number(loop->kp), number(loop->ti_s), number(loop->td_s));
        c.newValue = QStringLiteral("Kp=%1 Ti=%2 Td=%3").arg(number(c.kp), number(c.ti_s), number(c.td_s));
        emitCommand(c);
    });
}

void Faceplate::emitCommand(LoopCommand command)
{
    emit this->command(command);
    comment_->clear();
}

const LoopState* Faceplate::currentLoop() const
{
    for (const LoopState& loop : loops_)
        if (QString::fromStdString(loop.tag) == loop_)
            return &loop;
    return nullptr;
}

void Faceplate::showInstrument(const QString& tag, const std::vector<TagInfo>& tags, const std::vector<LoopState>& loops)
{
    instrument_ = tag;
    loops_ = loops;
    loop_.clear();
    // A loop by its own tag, or the loop whose PV this transmitter is.
    for (const LoopState& loop : loops)
        if (QString::fromStdString(loop.tag) == tag)
            loop_ = tag;
    if (loop_.isEmpty())
        for (const LoopState& loop : loops)
            if (QString::fromStdString(loop.pv_tag) == tag)
                loop_ = QString::fromStdString(loop.tag);
    const LoopState* loop = currentLoop();
    const QString pvTag = loop ? QString::fromStdString(loop->pv_tag) : tag;
    pvIndex_ = indexOf(tags, pvTag);
    spIndex_ = loop ? indexOf(tags, loop_ + QStringLiteral(".SP")) : -1;
    setTitle(loop ? tr("Faceplate %1 (PV %2)").arg(loop_, pvTag) : tr("Indicator %1").arg(tag));
    const TagInfo* info = pvIndex_ >= 0 ? &tags[std::size_t(pvIndex_)] : nullptr;
    description_->setText(loop ? QString::fromStdString(loop->description)
                               : info ? QString::fromStdString(info->description) : tr("(no value for this instrument)"));
    loopEditors_->setVisible(loop != nullptr);

    trend_->clearPens();
    if (info) {
        verstak::TrendPen pv;
        pv.tag = pvTag;
        pv.unit = QString::fromStdString(info->unit);
        pv.lowLimit = info->low_limit;
        pv.highLimit = info->high_limit;
        trend_->setLabels(pvTag, QString(), pv.unit);
        trend_->addPen(pv);
        limits_->setText(tr("low %1, high %2 %3").arg(number(info->low_limit), number(info->high_limit), pv.unit));
    } else {
        limits_->clear();
    }
    if (spIndex_ >= 0) {
        verstak::TrendPen sp;
        sp.tag = loop_ + QStringLiteral(".SP");
        sp.unit = QString::fromStdString(tags[std::size_t(spIndex_)].unit);
        sp.color = QColor(0x7f, 0x7f, 0x7f);
        trend_->addPen(sp);
    }
    if (loop) {
        const QSignalBlocker block(mode_);
        updating_ = true;
        sp_->setValue(loop->sp);
        op_->setRange(loop->op_low, loop->op_high);
        op_->setSuffix(loop->op_unit.empty() ? QString() : QLatin1Char(' ') + QString::fromStdString(loop->op_unit));
        op_->setValue(loop->op);
        kp_->setValue(loop->kp);
        ti_->setValue(loop->ti_s);
        td_->setValue(loop->td_s);
        if (auto* model = qobject_cast<QStandardItemModel*>(mode_->model()))
            model->item(2)->setEnabled(loop->cascade_available);
        updating_ = false;
    }
}

void Faceplate::appendRows(const std::vector<LiveSampleRow>& rows)
{
    if (pvIndex_ < 0)
        return;
    for (const LiveSampleRow& row : rows) {
        trend_->append(0, row.time_s, row.values[std::size_t(pvIndex_)]);
        if (spIndex_ >= 0)
            trend_->append(1, row.time_s, row.values[std::size_t(spIndex_)]);
    }
}

void Faceplate::update(const LiveFrame& frame, const std::vector<TagInfo>& tags)
{
    if (instrument_.isEmpty())
        return;
    loops_ = frame.loops;
    const QString unit = pvIndex_ >= 0 ? QString::fromStdString(tags[std::size_t(pvIndex_)].unit) : QString();
    pv_->setText(pvIndex_ >= 0 && std::size_t(pvIndex_) < frame.values.size()
                     ? QStringLiteral("%1 %2").arg(number(frame.values[std::size_t(pvIndex_)]), unit)
                     : QStringLiteral("—"));
    const LoopState* loop = currentLoop();
    if (!loop) {
        spNow_->setText(QStringLiteral("—"));
        opNow_->setText(QStringLiteral("—"));
        return;
    }
    spNow_->setText(QStringLiteral("%1 %2").arg(number(loop->sp), unit));
    opNow_->setText(QStringLiteral("%1 %2").arg(number(loop->op), QString::fromStdString(loop->op_unit)));
    const QSignalBlocker block(mode_);
    mode_->setCurrentIndex(mode_->findData(int(loop->mode)));
    // SP and OP editors follow the plant unless the user is editing them.
    if (!sp_->hasFocus())
        sp_->setValue(loop->sp);
    if (!op_->hasFocus())
        op_->setValue(loop->op);
    sp_->setEnabled(loop->mode != LoopMode::Cascade);
    applySp_->setEnabled(loop->mode != LoopMode::Cascade);
    op_->setEnabled(loop->mode == LoopMode::Manual);
    applyOp_->setEnabled(loop->mode == LoopMode::Manual);
}
