// The workbench window: one tab per domain workspace, File/Edit/Settings/Help menus,
// recent studies, drag and drop of study files, window state kept in QSettings.
#pragma once

#include <QMainWindow>
#include <QMap>

class QMenu;
class QTabWidget;
class QUndoGroup;
class Workspace;

class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Open a study file in the tab of its domain. Returns false and shows why.
    bool openStudy(const QString& path, bool showErrors = true);
    QList<Workspace*> workspaces() const { return workspaces_; }
    Workspace* currentWorkspace() const;
    /// Select the tab of a domain ("sdre"); returns it or nullptr.
    Workspace* showDomain(const QString& domainId);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createMenus();
    void newStudy();
    void openDialog();
    bool save();
    bool saveAs();
    void exportPlot();
    void exportReport();
    void showAbout();
    void chooseLanguage(const QString& code);
    void rememberRecent(const QString& path);
    void rebuildRecentMenu();
    void updateTitle();
    bool saveStudyTo(Workspace* workspace, const QString& path);
    bool confirmDiscard(Workspace* workspace);

    QTabWidget* tabs_;
    QList<Workspace*> workspaces_;
    QMap<Workspace*, QString> paths_; ///< file each workspace's study was loaded from / saved to
    QUndoGroup* undoGroup_;
    QMenu* recentMenu_ = nullptr;
};
