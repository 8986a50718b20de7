#include "BoundaryPlugin.h"
#include "BoundaryPanel.h"

namespace tfd::plugins {

QWidget* BoundaryPlugin::createPanel(QWidget* parent) { return new BoundaryPanel(*m_context, parent); }

}  // namespace tfd::plugins
