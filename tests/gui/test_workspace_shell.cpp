// GUI test of what every tab gets from the Workspace base class: the Study group's name and
// description edits (undoable, shown again on undo), the validation line, and the Run
// button that is disabled while a run is going.
#include "TaskRunner.h"
#include "shell/MainWindow.h"
#include "shell/StudyFile.h"
#include "shell/Workspace.h"

#include <QGroupBox>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QtTest>

namespace {

QGroupBox* studyBox(Workspace* workspace)
{
    for (QGroupBox* box : workspace->findChildren<QGroupBox*>())
        if (box->title() == QLatin1String("Study"))
            return box;
    return nullptr;
}

QPushButton* runButton(Workspace* workspace)
{
    return workspace->findChild<QPushButton*>(QStringLiteral("runButton"));
}

} // namespace

class TestWorkspaceShell : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("VerstakTest"));
        QCoreApplication::setApplicationName(QStringLiteral("gui-test"));
        QSettings().clear();
    }

    void everyTabSharesTheStudyGroupAndRunButton()
    {
        MainWindow window;
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // The tabs built on Workspace::setupLayout() and createStudyBox(parent).
        for (const char* domain : {"sdre", "lamps", "dock", "cluster", "prs"})
        {
            const QByteArray tab(domain);
            Workspace* workspace = window.showDomain(QLatin1String(domain));
            QVERIFY2(workspace, domain);
            const QStringList examples = workspace->exampleStudies();
            QVERIFY2(!examples.isEmpty(), tab.constData());
            workspace->loadStudy(studyfile::read(examples.first()), examples.first());
            QVERIFY2(runButton(workspace), tab.constData());
            QTRY_VERIFY_WITH_TIMEOUT(runButton(workspace)->isEnabled(), 120000);
            QCOMPARE(workspace->validationMessage(), QStringLiteral("✓ The study is valid."));

            QPushButton* run = runButton(workspace);
            QVERIFY2(run->text().endsWith(QLatin1String("(F5)")), qPrintable(run->text()));

            QGroupBox* box = studyBox(workspace);
            QVERIFY2(box, tab.constData());
            auto* name = box->findChild<QLineEdit*>();
            auto* description = box->findChild<QPlainTextEdit*>();
            QVERIFY(name && description);
            const std::string oldName = workspace->study().value("name", std::string());
            QCOMPARE(name->text(), QString::fromStdString(oldName));

            name->setText(QStringLiteral("Renamed study"));
            emit name->editingFinished();
            QCOMPARE(workspace->study().value("name", std::string()), std::string("Renamed study"));
            QCOMPARE(workspace->undoStack()->undoText(), QStringLiteral("Rename study"));
            workspace->undoStack()->undo();
            QCOMPARE(workspace->study().value("name", std::string()), oldName);
            QCOMPARE(name->text(), QString::fromStdString(oldName));

            description->setPlainText(QStringLiteral("A new description."));
            QCOMPARE(workspace->study().value("description", std::string()), std::string("A new description."));
            QCOMPARE(workspace->undoStack()->undoText(), QStringLiteral("Edit description"));
            // Only the description changed: the rest of the study is as loaded.
            verstak::Json expected = studyfile::read(examples.first());
            expected["description"] = "A new description.";
            QVERIFY2(workspace->study() == expected, tab.constData());

            QTRY_VERIFY_WITH_TIMEOUT(run->isEnabled(), 120000);
            workspace->runStudy();
            QVERIFY(!run->isEnabled());
            QTRY_VERIFY_WITH_TIMEOUT(run->isEnabled(), 120000);
            QVERIFY2(workspace->hasOutput(), tab.constData());
        }
    }

    void tabsRunTheirExampleWhenFirstShown()
    {
        QSettings().clear(); // start on the first tab (SDRE)
        MainWindow window;
        window.resize(1400, 900);
        // Built: every tab has its example loaded, none has run it.
        for (Workspace* w : window.workspaces())
        {
            QVERIFY2(!w->study().value("name", std::string()).empty(), qPrintable(w->domainId()));
            QVERIFY2(!w->hasOutput() && !w->taskRunner()->isRunning(), qPrintable(w->domainId()));
        }
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        Workspace* sdre = window.currentWorkspace();
        QCOMPARE(sdre->domainId(), QStringLiteral("sdre"));
        QTRY_VERIFY_WITH_TIMEOUT(sdre->hasOutput() && !sdre->taskRunner()->isRunning(), 120000);
        // The tabs not yet looked at still wait; a tab runs its example when it is shown.
        for (const char* domain : {"lamps", "dock"})
        {
            Workspace* w = nullptr;
            for (Workspace* candidate : window.workspaces())
                if (candidate->domainId() == QLatin1String(domain))
                    w = candidate;
            QVERIFY2(w && !w->hasOutput() && !w->taskRunner()->isRunning(), domain);
            QCOMPARE(window.showDomain(QLatin1String(domain)), w);
            QTRY_VERIFY_WITH_TIMEOUT(w->hasOutput() && !w->taskRunner()->isRunning(), 120000);
            QCOMPARE(w->lastOutput().title.empty(), false);
        }
    }
};

QTEST_MAIN(TestWorkspaceShell)
#include "test_workspace_shell.moc"
