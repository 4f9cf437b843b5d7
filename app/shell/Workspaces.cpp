#include "shell/Workspaces.h"

#include "cluster/ClusterWorkspace.h"
#include "column/ColumnWorkspace.h"
#include "dock/DockWorkspace.h"
#include "ins/InsWorkspace.h"
#include "lamps/LampsWorkspace.h"
#include "plasma/PlasmaWorkspace.h"
#include "prs/PrsWorkspace.h"
#include "sdre/SdreWorkspace.h"

QList<Workspace*> createWorkspaces(QWidget* parent)
{
    return {new SdreWorkspace(parent), new LampsWorkspace(parent), new DockWorkspace(parent),
            new ClusterWorkspace(parent), new ColumnWorkspace(parent), new PrsWorkspace(parent),
            new InsWorkspace(parent), new PlasmaWorkspace(parent)};
}
