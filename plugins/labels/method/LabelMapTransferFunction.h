#pragma once
// The label designer's TF kind ("label-map"): a colour, an opacity and an optional 1D TF per label
// of the document's label map (LabelMap.h), over the image's values inside the label. It renders
// through the render contract's LabelMap form: both renderers look up the nearest voxel's label
// and draw the smooth surface of the visible labels (LabelSurface), shaded. prepare() builds that
// surface for the TF's visible labels; changing only colours, opacities or a label's 1D TF keeps it.

#include "tfd/LabelMap.h"
#include "tfd/TransferFunction.h"
#include "tfd/TransferFunction1D.h"

#include <QColor>

#include <optional>

namespace tfd::labels {

void registerLabelMapKind();

// How one label is drawn.
struct LabelStyle {
    int value = 0;
    QString name;
    QColor colour;
    double opacity = 1.0;
    bool visible = true;
    // Over the image's values inside the label: colour and opacity (times `opacity`) from it
    // instead of the solid colour.
    std::optional<TransferFunction1D> tf;
    bool operator==(const LabelStyle& o) const;
};

class LabelMapTransferFunction final : public TransferFunction {
    Q_DECLARE_TR_FUNCTIONS(tfd::labels::LabelMapTransferFunction)

public:
    static QString kindName() { return QStringLiteral("label-map"); }
    static constexpr int kEntries = 256;

    explicit LabelMapTransferFunction(std::vector<LabelStyle> styles = {}, int field = 0);
    // Every segment visible in its own colour, opaque.
    static LabelMapTransferFunction forSegments(const std::vector<Segment>& segments);

    QString kind() const override { return kindName(); }
    std::unique_ptr<TransferFunction> clone() const override;
    QJsonObject toJson() const override;
    bool equals(const TransferFunction& other) const override;
    Classification classify(const ClassifyContext& context) const override;
    void prepare(const PrepareContext& context) const override;
    // Labels have no single colour per value.
    std::unique_ptr<TransferFunction1D> toOneDimensional(const ClassifyContext*) const override { return nullptr; }
    static std::unique_ptr<LabelMapTransferFunction> fromJsonLabels(const QJsonObject& json, QString* error);

    const std::vector<LabelStyle>& styles() const { return m_styles; }
    std::vector<LabelStyle>& styles() { return m_styles; }
    int field() const { return m_field; }
    // The row of each label value: its place in the list plus one for visible labels (0: hidden),
    // the first 255 labels.
    std::vector<std::uint8_t> rowOfValue() const;
    // Where prepare() keeps the surface of this TF's visible labels over `labels`.
    QString surfaceKey(const DerivedField& labels) const;
    // The entry colours of one style over the value range (kEntries of them).
    std::vector<Rgba> rowOf(const LabelStyle& style, const ValueRange& range) const;

private:
    std::vector<LabelStyle> m_styles;
    int m_field = 0;
};

}  // namespace tfd::labels
