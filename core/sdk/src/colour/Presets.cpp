#include "tfd/Presets.h"

namespace tfd {

namespace {

ControlPoint pt(double v, float r, float g, float b, float a) { return {v, {r, g, b, a}}; }

std::vector<TfPreset> makePresets() {
    using U = TfPreset::Units;
    std::vector<TfPreset> p;
    // Values follow the usual CT windows (bone > 300 HU, soft tissue 20-80 HU, fat -100 HU,
    // lung -900 to -500 HU, iodinated contrast 150-500 HU); colours and opacities are our own.
    p.push_back(
        {QStringLiteral("ct-overview"),
         TfPreset::tr("CT: overview (tissue veil, vessels, bone)"),
         QStringLiteral("CT"),
         U::Hounsfield,
         {pt(-1000, 0, 0, 0, 0), pt(-150, 0.55f, 0.35f, 0.25f, 0), pt(20, 0.8f, 0.45f, 0.35f, 0.004f), pt(120, 0.8f, 0.45f, 0.35f, 0.004f),
          pt(220, 0.85f, 0.1f, 0.08f, 0.35f), pt(380, 0.85f, 0.2f, 0.1f, 0.35f), pt(550, 0.95f, 0.9f, 0.8f, 0.8f), pt(3071, 1, 1, 0.95f, 0.9f)}});
    p.push_back({QStringLiteral("ct-bone"),
                 TfPreset::tr("CT: bone"),
                 QStringLiteral("CT"),
                 U::Hounsfield,
                 {pt(-1000, 0, 0, 0, 0), pt(150, 0.55f, 0.25f, 0.15f, 0), pt(300, 0.9f, 0.75f, 0.55f, 0.35f), pt(700, 1, 0.95f, 0.85f, 0.85f),
                  pt(3071, 1, 1, 1, 0.95f)}});
    p.push_back({QStringLiteral("ct-soft-tissue"),
                 TfPreset::tr("CT: soft tissue"),
                 QStringLiteral("CT"),
                 U::Hounsfield,
                 {pt(-1000, 0, 0, 0, 0), pt(-200, 0.6f, 0.4f, 0.3f, 0), pt(-80, 0.9f, 0.75f, 0.45f, 0.02f), pt(40, 0.8f, 0.3f, 0.25f, 0.08f),
                  pt(200, 1, 0.9f, 0.8f, 0.2f), pt(3071, 1, 1, 1, 0.3f)}});
    p.push_back({QStringLiteral("ct-skin"),
                 TfPreset::tr("CT: skin"),
                 QStringLiteral("CT"),
                 U::Hounsfield,
                 {pt(-1000, 0, 0, 0, 0), pt(-500, 0.9f, 0.7f, 0.55f, 0), pt(-300, 0.95f, 0.75f, 0.6f, 0.9f), pt(3071, 1, 0.8f, 0.65f, 0.9f)}});
    p.push_back({QStringLiteral("ct-lung"),
                 TfPreset::tr("CT: lung"),
                 QStringLiteral("CT"),
                 U::Hounsfield,
                 {pt(-1000, 0, 0, 0, 0), pt(-950, 0.3f, 0.5f, 0.9f, 0), pt(-750, 0.45f, 0.65f, 1, 0.08f), pt(-500, 0.7f, 0.8f, 1, 0.04f),
                  pt(-350, 0.7f, 0.8f, 1, 0), pt(3071, 1, 1, 1, 0)}});
    p.push_back({QStringLiteral("ct-angio"),
                 TfPreset::tr("CT: angiography (contrast vessels)"),
                 QStringLiteral("CT"),
                 U::Hounsfield,
                 {pt(-1000, 0, 0, 0, 0), pt(130, 0.6f, 0.05f, 0.05f, 0), pt(220, 0.9f, 0.15f, 0.1f, 0.5f), pt(450, 1, 0.6f, 0.5f, 0.7f),
                  pt(700, 1, 0.95f, 0.9f, 0.2f), pt(3071, 1, 1, 1, 0.2f)}});
    p.push_back({QStringLiteral("mr-default"),
                 TfPreset::tr("MR: default ramp"),
                 QStringLiteral("MR"),
                 U::RangeFraction,
                 {pt(0, 0, 0, 0, 0), pt(0.15, 0.4f, 0.3f, 0.25f, 0), pt(0.5, 0.85f, 0.7f, 0.55f, 0.08f), pt(1, 1, 1, 1, 0.6f)}});
    p.push_back({QStringLiteral("mr-bright"),
                 TfPreset::tr("MR: bright structures"),
                 QStringLiteral("MR"),
                 U::RangeFraction,
                 {pt(0, 0, 0, 0, 0), pt(0.45, 0.6f, 0.4f, 0.3f, 0), pt(0.7, 1, 0.85f, 0.6f, 0.4f), pt(1, 1, 1, 1, 0.9f)}});
    p.push_back({QStringLiteral("mr-mip-like"),
                 TfPreset::tr("MR: angiography (bright vessels)"),
                 QStringLiteral("MR"),
                 U::RangeFraction,
                 {pt(0, 0, 0, 0, 0), pt(0.6, 0.6f, 0.1f, 0.1f, 0), pt(0.8, 1, 0.4f, 0.3f, 0.5f), pt(1, 1, 1, 1, 0.9f)}});
    p.push_back({QStringLiteral("generic-ramp"),
                 TfPreset::tr("Any: ramp over the range"),
                 QString(),
                 U::RangeFraction,
                 {pt(0, 0, 0, 0, 0), pt(0.25, 0.55f, 0.35f, 0.25f, 0), pt(0.55, 0.85f, 0.65f, 0.5f, 0.05f), pt(1, 1, 1, 1, 0.8f)}});
    return p;
}

}  // namespace

TransferFunction1D TfPreset::apply(const ScalarField& field, int tableSize) const {
    TransferFunction1D tf(field.range(), tableSize);
    std::vector<ControlPoint> out;
    const ValueRange r = tf.range();
    for (ControlPoint p : points) {
        if (units == Units::RangeFraction) p.value = r.min + p.value * r.span();
        out.push_back(p);
    }
    if (units == Units::Hounsfield && !out.empty()) {
        // Constant beyond the data's own range: keep the preset's shape inside it exactly.
        if (out.back().value < r.max) out.push_back({r.max, out.back().colour});
    }
    tf.setPoints(std::move(out));
    return tf;
}

const std::vector<TfPreset>& TfPreset::all() {
    static const std::vector<TfPreset> presets = makePresets();
    return presets;
}

TfPreset TfPreset::fromWindow(const Volume::DisplayWindow& window, int index, bool inverted) {
    const double lo = window.centre - window.width / 2.0, hi = window.centre + window.width / 2.0;
    const float from = inverted ? 1.f : 0.f, to = inverted ? 0.f : 1.f;
    // Absolute data units, like the HU presets: the window means the same values on any data.
    return {QStringLiteral("window:%1").arg(index),
            tr("Data window: %1 (centre %2, width %3)").arg(window.name).arg(window.centre).arg(window.width),
            QString(),
            Units::Hounsfield,
            {pt(lo, from, from, from, 0.f), pt(hi, to, to, to, 0.6f)}};
}

const TfPreset* TfPreset::byId(const QString& id) {
    for (const auto& p : all())
        if (p.id == id) return &p;
    return nullptr;
}

const TfPreset& TfPreset::defaultFor(const ScalarField& field, const QString& modality) {
    const ValueRange r = field.range();
    // CT that is really in HU: air near -1000 and something denser than water.
    if (modality == QLatin1String("CT") && r.min < -500.0 && r.max > 200.0) return *byId(QStringLiteral("ct-overview"));
    if (modality == QLatin1String("MR")) return *byId(QStringLiteral("mr-default"));
    return *byId(QStringLiteral("generic-ramp"));
}

std::unique_ptr<TransferFunction> defaultTransferFunction(const Volume& volume) {
    if (volume.fieldCount() == 0) return std::make_unique<TransferFunction1D>();
    return std::make_unique<TransferFunction1D>(TransferFunction1D::defaultFor(volume.primary(), volume.modality));
}

}  // namespace tfd
