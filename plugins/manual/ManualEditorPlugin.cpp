#include "ManualEditorPlugin.h"
#include "TransferFunctionPlot.h"

#include "tfd/Document.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace tfd::plugins {

QWidget* ManualEditorPlugin::createPanel(QWidget* parent) {
    auto* panel = new QWidget(parent);
    auto* layout = new QVBoxLayout(panel);
    Document* doc = &m_context->document();
    auto* plot = new TransferFunctionPlot(doc, panel);
    layout->addWidget(plot, 1);
    auto* row = new QHBoxLayout;
    auto* hover = new QLabel(panel);
    hover->setObjectName(QStringLiteral("hoverLabel"));
    hover->setMinimumWidth(260);
    connect(plot, &TransferFunctionPlot::hoverChanged, hover, &QLabel::setText);
    auto* reset = new QPushButton(tr("Reset"), panel);
    reset->setToolTip(tr("Replace the transfer function by the default ramp for this volume"));
    connect(reset, &QPushButton::clicked, panel, [doc] {
        if (!doc->volume()) return;
        doc->editTransferFunction(std::make_unique<TransferFunction1D>(TransferFunction1D::defaultFor(doc->volume()->primary(), doc->volume()->modality)),
                                  tr("Reset transfer function"));
    });
    row->addWidget(hover, 1);
    row->addWidget(reset);
    layout->addLayout(row);
    return panel;
}

}  // namespace tfd::plugins
