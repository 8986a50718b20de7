#include "OpacityToolsPlugin.h"

#include <QPushButton>
#include <QVBoxLayout>

QWidget* OpacityToolsPlugin::createPanel(QWidget* parent) {
    auto* panel = new QWidget(parent);
    auto* layout = new QVBoxLayout(panel);
    auto* halve = new QPushButton(tr("Halve opacity"), panel);
    auto* invert = new QPushButton(tr("Invert opacity"), panel);
    connect(halve, &QPushButton::clicked, this, [this] { transformOpacity(tr("Halve opacity"), [](float a) { return a * 0.5f; }); });
    connect(invert, &QPushButton::clicked, this, [this] { transformOpacity(tr("Invert opacity"), [](float a) { return 1.f - a; }); });
    layout->addWidget(halve);
    layout->addWidget(invert);
    layout->addStretch();
    return panel;
}

void OpacityToolsPlugin::transformOpacity(const QString& text, float (*f)(float)) {
    tfd::Document& doc = m_context->document();
    const tfd::TransferFunction1D* current = doc.transferFunction1D();
    if (!current) return;
    auto edited = std::make_unique<tfd::TransferFunction1D>(*current);
    std::vector<tfd::ControlPoint> points = edited->points();
    for (auto& p : points) p.colour.a = f(p.colour.a);
    edited->setPoints(std::move(points));
    doc.editTransferFunction(std::move(edited), text);
}
