#pragma once
// A tidy layout for the history tree: leaves take consecutive columns in depth-first order, a
// parent is centred over its first and last child, rows are depths. Nodes never overlap and the
// layout of a subtree does not depend on its siblings.

#include "tfd/HistoryTree.h"

#include <QPointF>

#include <map>

namespace tfd::history {

// Node id -> (column, row) in layout units.
std::map<int, QPointF> layoutHistoryTree(const HistoryTree& tree);

}  // namespace tfd::history
