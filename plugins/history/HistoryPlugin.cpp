#include "HistoryPlugin.h"
#include "HistoryTreeView.h"

#include "tfd/Document.h"

#include <QHBoxLayout>
#include <QPushButton>
#include <QVBoxLayout>

namespace tfd::history {

QWidget* HistoryPlugin::createPanel(QWidget* parent) {
    auto* panel = new QWidget(parent);
    auto* layout = new QVBoxLayout(panel);
    Document* doc = &m_context->document();
    PluginContext* context = m_context;
    auto* view = new HistoryTreeView(doc, panel);
    auto* row = new QHBoxLayout;
    auto* save = new QPushButton(tr("Save Current TF"), panel);
    save->setObjectName(QStringLiteral("saveToHistoryButton"));
    save->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    save->setToolTip(tr("Add the current transfer function and a snapshot under the current node (Ctrl+T)"));
    connect(save, &QPushButton::clicked, panel, [doc, context] {
        doc->saveToHistory(context->renderer().snapshot(QSize(192, 144)));
        context->showStatusMessage(tr("Transfer function saved to the history tree."), 3000);
    });
    auto* remove = new QPushButton(tr("Delete Branch"), panel);
    remove->setObjectName(QStringLiteral("deleteBranchButton"));
    remove->setToolTip(tr("Delete the current node and everything below it (undoable)"));
    connect(remove, &QPushButton::clicked, panel, [doc] { doc->deleteHistoryBranch(doc->history()->currentId()); });
    auto updateButtons = [doc, remove] { remove->setEnabled(doc->history()->currentId() != -1); };
    connect(doc->history(), &HistoryTree::currentChanged, remove, updateButtons);
    connect(doc->history(), &HistoryTree::changed, remove, updateButtons);
    updateButtons();
    auto* fit = new QPushButton(tr("Fit"), panel);
    connect(fit, &QPushButton::clicked, view, [view] { view->fitInView(view->sceneRect(), Qt::KeepAspectRatio); });
    row->addWidget(save);
    row->addWidget(remove);
    row->addStretch();
    row->addWidget(fit);
    layout->addLayout(row);
    layout->addWidget(view, 1);
    return panel;
}

}  // namespace tfd::history
