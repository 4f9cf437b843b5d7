#include "shell/Workspaces.h"

#include "common/domain.h"

#include "column/ColumnWorkspace.h"
#include "lamps/LampsWorkspace.h"
#include "sdre/SdreWorkspace.h"

QList<Workspace*> createWorkspaces(QWidget* parent)
{
    QList<Workspace*> workspaces{new SdreWorkspace(parent), new LampsWorkspace(parent)};
    if (verstak::findDomain("column")) // the Column core registers its domain
        workspaces << new ColumnWorkspace(parent);
    return workspaces;
}
