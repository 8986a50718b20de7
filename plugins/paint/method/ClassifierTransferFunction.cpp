#include "ClassifierTransferFunction.h"

#include <algorithm>

namespace tfd::paint {

void registerClassifierKind() {
    TransferFunction::registerKind(ClassifierTransferFunction::kindName(),
                                   [](const QJsonObject& json, QString* error) -> std::unique_ptr<TransferFunction> {
                                       return ClassifierTransferFunction::fromJsonClassifier(json, error);
                                   });
}

ClassifierTransferFunction::ClassifierTransferFunction(ClassifierModel model, QColor colour, double opacity)
    : m_model(std::move(model)), m_colour(colour), m_opacity(std::clamp(opacity, 0.0, 1.0)) {}

std::unique_ptr<TransferFunction> ClassifierTransferFunction::clone() const { return std::make_unique<ClassifierTransferFunction>(*this); }

QJsonObject ClassifierTransferFunction::toJson() const {
    return {{"kind", kindName()}, {"model", m_model.toJson()}, {"colour", m_colour.name()}, {"opacity", m_opacity}};
}

bool ClassifierTransferFunction::equals(const TransferFunction& other) const {
    const auto* o = dynamic_cast<const ClassifierTransferFunction*>(&other);
    return o && o->m_model == m_model && o->m_colour == m_colour && o->m_opacity == m_opacity;
}

float ClassifierTransferFunction::opacityAt(float probability, double opacity) {
    const float t = std::clamp((probability - 0.4f) / 0.2f, 0.f, 1.f);
    return float(opacity) * t * t * (3.f - 2.f * t);
}

Classification ClassifierTransferFunction::classify(const ClassifyContext& context) const {
    const auto field = context.derived ? context.derived->find<DerivedField>(probabilityKey(m_model)) : nullptr;
    if (!field) return Classification::refused(tr("the voxels are not classified yet"));
    Table1D t;
    t.axis.derived = field;
    t.axis.range = {0.0, 1.0};
    t.axis.label = tr("keep probability");
    t.table.resize(kTableSize);
    for (int i = 0; i < kTableSize; ++i) {
        const float p = (float(i) + 0.5f) / float(kTableSize);
        t.table[std::size_t(i)] = {float(m_colour.redF()), float(m_colour.greenF()), float(m_colour.blueF()), opacityAt(p, m_opacity)};
    }
    return t;
}

void ClassifierTransferFunction::prepare(const PrepareContext& context) const {
    if (!context.volume || !context.derived || !m_model.isTrained()) return;
    probability(context.derived, context.volume, m_model, const_cast<JobControl*>(context.control));
}

std::unique_ptr<ClassifierTransferFunction> ClassifierTransferFunction::fromJsonClassifier(const QJsonObject& json, QString* error) {
    auto model = ClassifierModel::fromJson(json.value("model").toObject(), error);
    if (!model) return nullptr;
    const QColor colour(json.value("colour").toString());
    if (!colour.isValid()) {
        if (error) *error = tr("The classifier TF's colour \"%1\" is not a colour.").arg(json.value("colour").toString());
        return nullptr;
    }
    return std::make_unique<ClassifierTransferFunction>(std::move(*model), colour, json.value("opacity").toDouble(0.8));
}

}  // namespace tfd::paint
