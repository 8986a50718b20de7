#pragma once
// The 2D TF kind ("tf2d", Kniss, Kindlmann and Hansen 2001): colour and opacity over two per-voxel
// attributes, by default the data value and the gradient magnitude, so a boundary's arch in the
// joint histogram can be selected without the false boundaries a 1D TF cannot tell apart. The TF
// is a list of widgets in the attributes' units (value in data units, gradient magnitude in data
// units per mm, second derivative per mm^2), optionally over a separable part (a 1D TF times a
// gradient opacity curve, as 3D Slicer writes them). It classifies into the render contract's 2D
// table over the attributes' ranges in the volume; the gradient and second derivative come from
// the document's derived data (prepare() computes them, shared with boundary emphasis).
//
// Interchange (docs/TF2D.md): {"kind": "tf2d", "attributes": ["value", "gradient-magnitude"],
//   "widgets": [{"shape": "rectangle", "value": [lo, hi], "gradient": [lo, hi], "color": [r, g, b], "opacity": a},
//               {"shape": "triangle", "value": apex, "halfWidth": w, "gradient": [lo, hi], ...},
//               {"shape": "gaussian", "centre": [v, g], "sigma": [sv, sg], "angle": degrees, ...}]}
// plus optional "falloff" per widget, "field", "kernel", "resolution", "aspect" and "separable".

#include "tfd/TransferFunction.h"
#include "tfd/TransferFunction1D.h"

#include <QCoreApplication>

#include <algorithm>
#include <optional>
#include <vector>

namespace tfd::tf2d {

// One axis of the 2D TF: the value of a field, a derivative of the TF's field, the TF's field's
// occlusion (the occlusion spectrum, core/sdk Occlusion.h: [0, 1], radius 4 voxels unless the
// Visibility designer computed another; or at a radius the axis names, "occlusion:R"), or another
// field.
struct Attribute {
    enum class Kind { Value, GradientMagnitude, SecondDerivative, Field, Occlusion };
    Kind kind = Kind::Value;
    int field = 0;   // Field: which one (Value and the derivatives use the TF's field)
    int radius = 0;  // Occlusion: its radius in voxels, 1 to 32; 0: the document's one per field

    // "value", "gradient-magnitude", "second-derivative", "field:K", "occlusion", "occlusion:R"
    QString name() const;
    static std::optional<Attribute> parse(const QString& name);
    bool isDerived() const { return kind == Kind::GradientMagnitude || kind == Kind::SecondDerivative || kind == Kind::Occlusion; }
    bool operator==(const Attribute&) const = default;
};

// A widget in the plane of the two attributes (x: the first, y: the second).
struct Widget {
    enum class Shape { Rectangle, Triangle, Gaussian };
    Shape shape = Shape::Triangle;
    // Rectangle: [x0, x1] x [y0, y1]. Triangle: apex at x = centreX and y = 0, half width
    // `halfWidth` at y = y1, kept between y0 and y1. Gaussian: centre, sigma, rotated by `angle`.
    double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
    double centreX = 0.5, centreY = 0.5, halfWidth = 0.1, sigmaX = 0.1, sigmaY = 0.1, angleDegrees = 0.0;
    Rgba colour{1.f, 1.f, 1.f, 0.5f};  // colour.a is the peak opacity
    // Rectangles and triangles: the fraction of their half size over which opacity ramps up from
    // the edge (0: hard edges). Gaussians fall off by themselves.
    float falloff = 0.f;

    // Opacity at (x, y), in [0, colour.a]; `aspect` is the TF's (a Gaussian turns in the plane
    // where y is measured in units of it).
    float opacityAt(double x, double y, double aspect = 1.0) const;
    // The bounding box, for drawing and hit tests.
    void bounds(double& left, double& right, double& bottom, double& top, double aspect = 1.0) const;
    bool operator==(const Widget&) const = default;
};

// Colour where the opacities combine: a = 1 - prod(1 - a_i), colour weighted by opacity.
Rgba compose(const std::vector<std::pair<Rgba, float>>& layers);

class TransferFunction2D final : public TransferFunction {
    Q_DECLARE_TR_FUNCTIONS(tfd::tf2d::TransferFunction2D)

public:
    static QString kindName() { return QStringLiteral("tf2d"); }
    static constexpr double kDefaultKernel = 0.5;  // the derivatives' kernel, as boundary emphasis uses
    static constexpr int kDefaultWidth = 256, kDefaultHeight = 128;

    // A separable part: a 1D TF over the first attribute, its opacity times a piecewise-linear
    // opacity over the second (3D Slicer's scalar and gradient opacity).
    struct Separable {
        TransferFunction1D value;
        std::vector<std::pair<double, float>> secondOpacity;  // (attribute value, opacity), sorted
        float secondOpacityAt(double y) const;
        bool operator==(const Separable& o) const { return value.equals(o.value) && secondOpacity == o.secondOpacity; }
    };

    TransferFunction2D() = default;

    QString kind() const override { return kindName(); }
    std::unique_ptr<TransferFunction> clone() const override { return std::make_unique<TransferFunction2D>(*this); }
    QJsonObject toJson() const override;
    bool equals(const TransferFunction& other) const override;
    Classification classify(const ClassifyContext& context) const override;
    void prepare(const PrepareContext& context) const override;
    static std::unique_ptr<TransferFunction2D> fromJson2D(const QJsonObject& json, QString* error);

    int field() const { return m_field; }
    void setField(int field) { m_field = std::max(0, field); }
    const Attribute& x() const { return m_x; }
    const Attribute& y() const { return m_y; }
    void setAttributes(Attribute x, Attribute y) { m_x = x, m_y = y; }
    double kernel() const { return m_kernel; }
    // The derivatives' Gaussian in finest voxels (0: unsmoothed central differences).
    void setKernel(double kernel) { m_kernel = std::max(0.0, kernel); }
    const std::vector<Widget>& widgets() const { return m_widgets; }
    void setWidgets(std::vector<Widget> widgets) { m_widgets = std::move(widgets); }
    const std::optional<Separable>& separable() const { return m_separable; }
    void setSeparable(std::optional<Separable> s) { m_separable = std::move(s); }
    int width() const { return m_width; }
    int height() const { return m_height; }
    // y units per x unit of the plane Gaussians turn in ("aspect" in JSON; 1 when absent). The
    // designer sets it to the histogram's proportions, so a turn looks like one there.
    double aspect() const { return m_aspect; }
    void setAspect(double aspect) { m_aspect = aspect > 0 ? aspect : 1.0; }

    // Colour and opacity at (x, y) in the attributes' units.
    Rgba evaluate(double x, double y) const;
    // The attributes' ranges in a volume (value: the field's; gradient: 0 to its maximum;
    // second derivative: symmetric about 0), in the TF's units; nullopt while derived data is
    // missing.
    std::optional<ValueRange> rangeOf(const Attribute& a, const Volume& volume, const DerivedData* derived) const;
    // The key of the derived data an attribute reads (empty for fields).
    QString derivedKey(const Attribute& a) const;
    // Data units per voxel-length -> per mm (gradient) or per mm^2 (second derivative).
    static double unitScale(const Attribute& a, const Volume& volume);

private:
    int m_field = 0;
    Attribute m_x{Attribute::Kind::Value, 0}, m_y{Attribute::Kind::GradientMagnitude, 0};
    double m_kernel = kDefaultKernel;
    int m_width = kDefaultWidth, m_height = kDefaultHeight;
    double m_aspect = 1.0;
    std::vector<Widget> m_widgets;
    std::optional<Separable> m_separable;
};

// The occlusion an axis reads: the document's one per field, or the one at the axis's radius;
// computed and stored when missing.
std::shared_ptr<const DerivedField> occlusionOf(const Attribute& a, int field, DerivedData* store, const std::shared_ptr<const Volume>& volume,
                                                const JobControl* control);

// Registers the kind's factory (the plugin does in initialize(); tests do themselves).
void registerKind();

}  // namespace tfd::tf2d
