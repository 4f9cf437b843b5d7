// The workspaces this program has, in tab order (one per domain with a workspace).
#pragma once

#include <QList>

class QWidget;
class Workspace;

QList<Workspace*> createWorkspaces(QWidget* parent);
