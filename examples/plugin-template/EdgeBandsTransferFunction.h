#pragma once
// A second example kind, "org.example.edge-bands": the bands of BandsTransferFunction shown only
// where the value changes, on boundaries. Opacity is the band's times a ramp over the gradient
// magnitude (as a fraction of its largest value in the volume), from `edge.from` (nothing) to
// `edge.to` (the band's full opacity). It classifies into a 2D table over (value, gradient
// magnitude), the gradient being derived data: prepare() computes it once per volume through the
// SDK (tfd::derived::derivatives, kept in the document's store), and until then classify()
// refuses, saying so, and the host shows that instead of drawing.
#include "BandsTransferFunction.h"

namespace example {

struct EdgeRamp {
    double from = 0.05, to = 0.3;  // fractions of the largest gradient magnitude
    bool operator==(const EdgeRamp&) const = default;
};

class EdgeBandsTransferFunction final : public tfd::TransferFunction {
    Q_DECLARE_TR_FUNCTIONS(example::EdgeBandsTransferFunction)

public:
    static QString kindName() { return QStringLiteral("org.example.edge-bands"); }
    static constexpr int kValueBins = 256, kGradientBins = 64;
    static constexpr double kKernel = 0.5;  // the derivatives' smoothing, in voxels

    explicit EdgeBandsTransferFunction(BandsTransferFunction bands = {}, EdgeRamp edge = {});

    QString kind() const override { return kindName(); }
    std::unique_ptr<tfd::TransferFunction> clone() const override { return std::make_unique<EdgeBandsTransferFunction>(*this); }
    QJsonObject toJson() const override;
    bool equals(const tfd::TransferFunction& other) const override;
    void prepare(const tfd::PrepareContext& context) const override;
    tfd::Classification classify(const tfd::ClassifyContext& context) const override;
    static std::unique_ptr<EdgeBandsTransferFunction> fromJsonEdgeBands(const QJsonObject& json, QString* error);

    const BandsTransferFunction& bands() const { return m_bands; }
    const EdgeRamp& edge() const { return m_edge; }
    // Colour and opacity at a value and a gradient magnitude given as a fraction of the largest.
    tfd::Rgba evaluate(double value, double gradientFraction) const;

private:
    BandsTransferFunction m_bands;
    EdgeRamp m_edge;
};

}  // namespace example
