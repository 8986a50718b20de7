#pragma once
// An example TF kind, "org.example.bands": value bands, each a tent of opacity around a centre
// with its own colour. Where bands overlap, the more opaque one wins. The kind is the plugin's
// own: it is stored as JSON with its "kind", rebuilt through the factory the plugin registers,
// and rendered through the render contract: it classifies into a 1D table, which every renderer
// of TF Designer draws (with pre-integration), without knowing the kind.
#include <tfd/SDK.h>

#include <QColor>

namespace example {

struct Band {
    double centre = 0.0;
    double width = 100.0;  // full width of the tent, data units
    QColor colour{255, 200, 150};
    float opacity = 0.5f;
    bool operator==(const Band&) const = default;
};

class BandsTransferFunction final : public tfd::TransferFunction {
    Q_DECLARE_TR_FUNCTIONS(example::BandsTransferFunction)

public:
    static QString kindName() { return QStringLiteral("org.example.bands"); }
    static constexpr int kTableSize = 512;

    explicit BandsTransferFunction(tfd::ValueRange range = {0.0, 1.0}, std::vector<Band> bands = {});

    QString kind() const override { return kindName(); }
    std::unique_ptr<tfd::TransferFunction> clone() const override { return std::make_unique<BandsTransferFunction>(*this); }
    QJsonObject toJson() const override;
    bool equals(const tfd::TransferFunction& other) const override;
    tfd::Classification classify(const tfd::ClassifyContext& context) const override;
    static std::unique_ptr<BandsTransferFunction> fromJsonBands(const QJsonObject& json, QString* error);

    const tfd::ValueRange& range() const { return m_range; }
    const std::vector<Band>& bands() const { return m_bands; }
    BandsTransferFunction withBands(std::vector<Band> bands) const { return BandsTransferFunction(m_range, std::move(bands)); }
    // Colour and opacity at a value: the most opaque band's.
    tfd::Rgba evaluate(double value) const;
    // The table the classification holds: kTableSize entries at bin centres over range().
    std::vector<tfd::Rgba> table() const;

private:
    tfd::ValueRange m_range;
    std::vector<Band> m_bands;
};

}  // namespace example
