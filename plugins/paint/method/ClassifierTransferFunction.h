#pragma once
// The paint designer's TF kind ("paint-classifier"): a trained classifier and the colour the kept
// voxels take. It renders through the render contract's 1D table over a derived field, the keep
// probability, so both renderers draw it with trilinear probability (a smooth surface where a
// voxel mask would be blocky), pre-integration and shading from the probability's gradient.
// prepare() classifies the volume when its probability is not in the derived data yet, so the TF
// is self-contained: opened over another volume of the same modality, it classifies that one
// with the saved features' normalisation (issue 27's reuse).

#include "PaintClassifier.h"
#include "tfd/TransferFunction.h"
#include "tfd/TransferFunction1D.h"

#include <QColor>

namespace tfd::paint {

void registerClassifierKind();

class ClassifierTransferFunction final : public TransferFunction {
    Q_DECLARE_TR_FUNCTIONS(tfd::paint::ClassifierTransferFunction)

public:
    static QString kindName() { return QStringLiteral("paint-classifier"); }
    static constexpr int kTableSize = 256;

    explicit ClassifierTransferFunction(ClassifierModel model, QColor colour = QColor(230, 120, 60), double opacity = 0.8);

    QString kind() const override { return kindName(); }
    std::unique_ptr<TransferFunction> clone() const override;
    QJsonObject toJson() const override;
    bool equals(const TransferFunction& other) const override;
    Classification classify(const ClassifyContext& context) const override;
    void prepare(const PrepareContext& context) const override;
    // A kept region has no single colour per value: no 1D form ("Make TF" fits one).
    std::unique_ptr<TransferFunction1D> toOneDimensional(const ClassifyContext*) const override { return nullptr; }
    static std::unique_ptr<ClassifierTransferFunction> fromJsonClassifier(const QJsonObject& json, QString* error);

    const ClassifierModel& model() const { return m_model; }
    const QColor& colour() const { return m_colour; }
    double opacity() const { return m_opacity; }
    // Opacity of a probability: smooth from 0.4 to 0.6, so the surface is the 0.5 level.
    static float opacityAt(float probability, double opacity);

private:
    ClassifierModel m_model;
    QColor m_colour;
    double m_opacity;
};

}  // namespace tfd::paint
