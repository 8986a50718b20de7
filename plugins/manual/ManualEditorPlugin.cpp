#include "ManualEditorPlugin.h"
#include "ManualEditorPanel.h"

#include "tfd/Document.h"
#include "tfd/InteractionState.h"

namespace tfd::manual {

QWidget* ManualEditorPlugin::createPanel(QWidget* parent) {
    return new ManualEditorPanel(&m_context->document(), &m_context->interaction(), m_context, parent);
}

}  // namespace tfd::manual
