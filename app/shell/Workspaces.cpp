#include "shell/Workspaces.h"

#include "sdre/SdreWorkspace.h"

QList<Workspace*> createWorkspaces(QWidget* parent)
{
    return {new SdreWorkspace(parent)};
}
