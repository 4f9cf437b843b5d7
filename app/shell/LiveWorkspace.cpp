#include "shell/LiveWorkspace.h"

#include "AlarmList.h"
#include "Historian.h"
#include "HistorianJournals.h"
#include "LiveSession.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>

LiveWorkspace::LiveWorkspace(const std::string& domainId, QWidget* parent)
    : Workspace(domainId, parent), historian_(new verstak::Historian(this)), session_(new verstak::LiveSession(this)),
      alarms_(new verstak::AlarmList(this)), journals_(new verstak::HistorianJournals(historian_, tr("Regulation violations"), this))
{
    alarms_->setHistorian(historian_);
    alarms_->setClock([this] { return archiveTime(); });
    connect(alarms_, &verstak::AlarmList::acknowledged, this, [this] { refreshJournals(); });
    session_->setFrameHandler([this] { return pullFrame(); });
    connect(historian_, &verstak::Historian::writeFailed, this,
            [this](const QString& message) { emit statusMessage(tr("Archive: %1").arg(message)); });
}

LiveWorkspace::~LiveWorkspace()
{
    // The worker may still publish into the archive: stop it while both exist.
    session_->stop();
}

void LiveWorkspace::stopLive()
{
    if (!session_->isRunning()) {
        session_->stopFrames();
        return;
    }
    session_->stop();
    historian_->flush();
}

bool LiveWorkspace::isLive() const { return session_->isRunning(); }

void LiveWorkspace::startWorker(verstak::LiveWorker* worker, const QString& threadName) { session_->start(worker, threadName); }

void LiveWorkspace::startFrames() { session_->startFrames(); }

QComboBox* LiveWorkspace::createSpeedBox(QWidget* parent, const QList<QPair<QString, double>>& choices, double initial)
{
    speed_ = new QComboBox(parent);
    speed_->setObjectName(QStringLiteral("speed"));
    for (const auto& [label, factor] : choices)
        speed_->addItem(label, factor);
    connect(speed_, &QComboBox::activated, this, [this] { setSpeed(speed_->currentData().toDouble()); });
    setSpeed(initial);
    return speed_;
}

QPushButton* LiveWorkspace::createPauseButton(QWidget* parent)
{
    pause_ = new QPushButton(tr("Pause"), parent);
    pause_->setObjectName(QStringLiteral("pause"));
    pause_->setCheckable(true);
    connect(pause_, &QPushButton::toggled, this, &LiveWorkspace::setPaused);
    return pause_;
}

void LiveWorkspace::setSpeed(double factor)
{
    speedFactor_ = factor;
    if (speed_) {
        const int index = speed_->findData(factor);
        if (index >= 0)
            speed_->setCurrentIndex(index);
    }
    session_->setSpeed(factor);
}

void LiveWorkspace::setPaused(bool paused)
{
    paused_ = paused;
    if (pause_) {
        const QSignalBlocker block(pause_);
        pause_->setChecked(paused);
        pause_->setText(paused ? tr("Resume") : tr("Pause"));
    }
    session_->setPaused(paused);
}

void LiveWorkspace::applyPacing()
{
    session_->setSpeed(speedFactor_);
    session_->setPaused(paused_);
}

double LiveWorkspace::meanFrameMilliseconds() const { return session_->meanFrameMilliseconds(); }
double LiveWorkspace::maxFrameMilliseconds() const { return session_->maxFrameMilliseconds(); }
int LiveWorkspace::frameCount() const { return session_->frameCount(); }

QTableWidget* LiveWorkspace::alarmTable() const { return alarms_->table(); }
QTableWidget* LiveWorkspace::violationJournal() const { return journals_->violations(); }
QTableWidget* LiveWorkspace::decisionJournal() const { return journals_->decisions(); }

void LiveWorkspace::acknowledgeAlarms(int row) { alarms_->acknowledge(row); }

void LiveWorkspace::refreshJournals() { journals_->refresh(); }

QWidget* LiveWorkspace::createArchiveRow(QWidget* parent)
{
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    archive_ = new QLineEdit(row);
    archive_->setPlaceholderText(tr("next to the study, or the application data folder"));
    auto* browse = new QPushButton(tr("…"), row);
    browse->setMaximumWidth(30);
    layout->addWidget(archive_, 1);
    layout->addWidget(browse);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Archive database"), archivePath(), tr("SQLite archive (*.sqlite)"),
                                                          nullptr, QFileDialog::DontConfirmOverwrite);
        if (!path.isEmpty())
            setArchivePath(path);
    });
    return row;
}

void LiveWorkspace::setArchivePath(const QString& path)
{
    if (archive_)
        archive_->setText(path);
}

QString LiveWorkspace::archivePath() const
{
    if (archive_ && !archive_->text().trimmed().isEmpty())
        return archive_->text().trimmed();
    const QFileInfo file(source());
    if (!source().isEmpty() && !source().startsWith(QLatin1Char(':')) && file.dir().exists())
        return file.dir().filePath(file.completeBaseName() + QStringLiteral(".archive.sqlite"));
    const verstak::Json& s = study();
    const std::string name = s.is_object() && s.contains("name") && s["name"].is_string() ? s["name"].get<std::string>() : std::string();
    return verstak::defaultHistorianPath(name.empty() ? domainId() : QString::fromStdString(name));
}

bool LiveWorkspace::openHistorian(QString* error)
{
    // A database server configured in the settings ("historian" group) is used as it is;
    // otherwise the SQLite file this tab names.
    QSettings settings;
    verstak::HistorianConfig config = verstak::HistorianConfig::fromSettings(settings, verstak::HistorianConfig());
    if (config.driver == QLatin1String("QSQLITE"))
        config.database = archivePath();
    if (historian_->isOpen() && historian_->config().driver == config.driver && historian_->config().database == config.database)
        return true;
    historian_->close();
    return historian_->open(config, error);
}

QVector<int> LiveWorkspace::registerTags(const QList<TagSpec>& tags)
{
    QVector<int> ids;
    ids.reserve(tags.size());
    for (const TagSpec& t : tags)
        ids.append(historian_->registerTag(t.tag, t.unit, t.description));
    return ids;
}

verstak::TrendView::HistoryProvider LiveWorkspace::historyProvider() const
{
    verstak::Historian* historian = historian_;
    return [historian](const QString& tag, double t0, double t1, int maxPoints) {
        return historian->isOpen() ? historian->samples(tag, t0, t1, maxPoints) : QVector<QPointF>();
    };
}
