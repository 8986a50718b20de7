#include "tfd/ColourMaps.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace tfd {

namespace {

using Vec3 = std::array<double, 3>;
constexpr double kPi = std::numbers::pi;

// --- Colour space conversions, as VTK's vtkMath does them (sRGB, D65 white) --------------------

double linearFromSrgb(double c) { return c > 0.04045 ? std::pow((c + 0.055) / 1.055, 2.4) : c / 12.92; }
double srgbFromLinear(double c) { return c > 0.0031308 ? 1.055 * std::pow(c, 1.0 / 2.4) - 0.055 : 12.92 * c; }

constexpr Vec3 kWhite{0.9505, 1.000, 1.089};

Vec3 labFromRgb(const Rgb& rgb) {
    const double r = linearFromSrgb(rgb[0]), g = linearFromSrgb(rgb[1]), b = linearFromSrgb(rgb[2]);
    const Vec3 xyz{0.4124 * r + 0.3576 * g + 0.1805 * b, 0.2126 * r + 0.7152 * g + 0.0722 * b, 0.0193 * r + 0.1192 * g + 0.9505 * b};
    auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
    const double fx = f(xyz[0] / kWhite[0]), fy = f(xyz[1] / kWhite[1]), fz = f(xyz[2] / kWhite[2]);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Rgb rgbFromLab(const Vec3& lab) {
    const double fy = (lab[0] + 16.0) / 116.0, fx = lab[1] / 500.0 + fy, fz = fy - lab[2] / 200.0;
    auto finv = [](double t) { return t * t * t > 0.008856 ? t * t * t : (t - 16.0 / 116.0) / 7.787; };
    const double x = kWhite[0] * finv(fx), y = kWhite[1] * finv(fy), z = kWhite[2] * finv(fz);
    double r = srgbFromLinear(3.2406 * x - 1.5372 * y - 0.4986 * z);
    double g = srgbFromLinear(-0.9689 * x + 1.8758 * y + 0.0415 * z);
    double b = srgbFromLinear(0.0557 * x - 0.2040 * y + 1.0570 * z);
    // Out of gamut: scale the brightest channel down to 1, then clip below at 0 (VTK's choice).
    const double top = std::max({r, g, b});
    if (top > 1.0) r /= top, g /= top, b /= top;
    return {float(std::max(r, 0.0)), float(std::max(g, 0.0)), float(std::max(b, 0.0))};
}

Vec3 hsvFromRgb(const Rgb& c) {
    const double r = c[0], g = c[1], b = c[2];
    const double top = std::max({r, g, b}), bottom = std::min({r, g, b}), range = top - bottom;
    const double v = top, s = top > 0.0 ? range / top : 0.0;
    double h = 0.0;
    if (s > 0.0) {
        if (r == top)
            h = (g - b) / range / 6.0;
        else if (g == top)
            h = (2.0 + (b - r) / range) / 6.0;
        else
            h = (4.0 + (r - g) / range) / 6.0;
        if (h < 0.0) h += 1.0;
    }
    return {h, s, v};
}

Rgb rgbFromHsv(const Vec3& hsv) {
    const double h = hsv[0] - std::floor(hsv[0]), s = hsv[1], v = hsv[2];
    const double sector = h * 6.0;
    const int i = std::min(int(sector), 5);
    const double f = sector - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    const Vec3 out = i == 0   ? Vec3{v, t, p}
                     : i == 1 ? Vec3{q, v, p}
                     : i == 2 ? Vec3{p, v, t}
                     : i == 3 ? Vec3{p, q, v}
                     : i == 4 ? Vec3{t, p, v}
                              : Vec3{v, p, q};
    return {float(out[0]), float(out[1]), float(out[2])};
}

// --- Moreland's diverging interpolation (Msh: magnitude, saturation, hue of L*a*b*) ------------

Vec3 mshFromLab(const Vec3& lab) {
    const double m = std::sqrt(lab[0] * lab[0] + lab[1] * lab[1] + lab[2] * lab[2]);
    return {m, m > 0.001 ? std::acos(lab[0] / m) : 0.0, m > 0.001 ? std::atan2(lab[2], lab[1]) : 0.0};
}

Vec3 labFromMsh(const Vec3& msh) {
    return {msh[0] * std::cos(msh[1]), msh[0] * std::sin(msh[1]) * std::cos(msh[2]), msh[0] * std::sin(msh[1]) * std::sin(msh[2])};
}

double angleBetween(double a, double b) {
    double d = std::fmod(std::abs(a - b), 2 * kPi);
    return d > kPi ? 2 * kPi - d : d;
}

// The hue an unsaturated end takes so that the path towards the saturated one stays smooth.
double spunHue(const Vec3& saturated, double unsaturatedM) {
    if (saturated[0] >= unsaturatedM - 0.1) return saturated[2];
    const double spin = saturated[1] * std::sqrt(unsaturatedM * unsaturatedM - saturated[0] * saturated[0]) / (saturated[0] * std::sin(saturated[1]));
    return saturated[2] > -0.3 * kPi ? saturated[2] + spin : saturated[2] - spin;
}

Rgb diverging(double s, const Rgb& a, const Rgb& b) {
    Vec3 m1 = mshFromLab(labFromRgb(a)), m2 = mshFromLab(labFromRgb(b));
    // Two distinct saturated hues: go through an unsaturated (white) middle.
    if (m1[1] > 0.05 && m2[1] > 0.05 && angleBetween(m1[2], m2[2]) > kPi / 3.0) {
        const double middle = std::max({m1[0], m2[0], 88.0});
        if (s < 0.5) {
            m2 = {middle, 0.0, 0.0};
            s *= 2.0;
        } else {
            m1 = {middle, 0.0, 0.0};
            s = 2.0 * s - 1.0;
        }
    }
    if (m1[1] < 0.05 && m2[1] > 0.05)
        m1[2] = spunHue(m2, m1[0]);
    else if (m2[1] < 0.05 && m1[1] > 0.05)
        m2[2] = spunHue(m1, m2[0]);
    Vec3 m;
    for (int i = 0; i < 3; ++i) m[i] = (1.0 - s) * m1[i] + s * m2[i];
    return rgbFromLab(labFromMsh(m));
}

Rgb lerp(const Rgb& a, const Rgb& b, double s) {
    return {float(a[0] + (b[0] - a[0]) * s), float(a[1] + (b[1] - a[1]) * s), float(a[2] + (b[2] - a[2]) * s)};
}

Rgb interpolate(ColourSpace space, bool hsvWrap, double s, const Rgb& a, const Rgb& b) {
    switch (space) {
        case ColourSpace::RGB: return lerp(a, b, s);
        case ColourSpace::Step: return b;  // (x_i, x_i+1] takes the upper node's colour
        case ColourSpace::Diverging: return diverging(s, a, b);
        case ColourSpace::Lab: {
            const Vec3 la = labFromRgb(a), lb = labFromRgb(b);
            return rgbFromLab({la[0] + (lb[0] - la[0]) * s, la[1] + (lb[1] - la[1]) * s, la[2] + (lb[2] - la[2]) * s});
        }
        case ColourSpace::HSV: {
            Vec3 ha = hsvFromRgb(a), hb = hsvFromRgb(b);
            if (hsvWrap && std::abs(ha[0] - hb[0]) > 0.5) (ha[0] > hb[0] ? ha[0] : hb[0]) -= 1.0;
            Vec3 h;
            for (int i = 0; i < 3; ++i) h[i] = ha[i] + (hb[i] - ha[i]) * s;
            if (h[0] < 0.0) h[0] += 1.0;
            return rgbFromHsv(h);
        }
    }
    return a;
}

// vtkPiecewiseFunction's shaping of the parameter between two nodes by the lower one's midpoint
// and sharpness: sharpness 0 is linear, 1 a step at the midpoint, between a Hermite curve.
double shaped(double a, double b, double s, float midpoint, float sharpness) {
    const double m = std::clamp(double(midpoint), 1e-5, 1.0 - 1e-5);
    s = s < m ? 0.5 * s / m : 0.5 + 0.5 * (s - m) / (1.0 - m);
    if (sharpness > 0.99f) return s < 0.5 ? a : b;
    if (sharpness < 0.01f) return a + (b - a) * s;
    const double power = 1.0 + 10.0 * sharpness;
    if (s < 0.5)
        s = 0.5 * std::pow(2.0 * s, power);
    else if (s > 0.5)
        s = 1.0 - 0.5 * std::pow(2.0 * (1.0 - s), power);
    const double ss = s * s, sss = ss * s;
    const double tangent = (1.0 - sharpness) * (b - a);
    return (2 * sss - 3 * ss + 1) * a + (-2 * sss + 3 * ss) * b + (2 * sss - 3 * ss + s) * tangent;
}

template <class Node>
std::size_t upperIndex(const std::vector<Node>& nodes, double x) {
    return std::size_t(std::upper_bound(nodes.begin(), nodes.end(), x, [](double v, const Node& n) { return v < n.x; }) - nodes.begin());
}

}  // namespace

std::optional<ColourSpace> colourSpaceByName(const QString& name) {
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("rgb")) return ColourSpace::RGB;
    if (n == QLatin1String("hsv")) return ColourSpace::HSV;
    if (n == QLatin1String("lab") || n == QLatin1String("cielab") || n == QLatin1String("lab/ciede2000")) return ColourSpace::Lab;
    if (n == QLatin1String("diverging")) return ColourSpace::Diverging;
    if (n == QLatin1String("step")) return ColourSpace::Step;
    return std::nullopt;
}

QString colourSpaceName(ColourSpace space) {
    switch (space) {
        case ColourSpace::RGB: return QStringLiteral("RGB");
        case ColourSpace::HSV: return QStringLiteral("HSV");
        case ColourSpace::Lab: return QStringLiteral("Lab");
        case ColourSpace::Diverging: return QStringLiteral("Diverging");
        case ColourSpace::Step: return QStringLiteral("Step");
    }
    return {};
}

Rgb ColourRamp::at(double x) const {
    if (nodes.empty()) return {0.f, 0.f, 0.f};
    if (x <= nodes.front().x) return nodes.front().rgb;
    if (x >= nodes.back().x) return nodes.back().rgb;
    const std::size_t hi = upperIndex(nodes, x);
    const ColourNode &a = nodes[hi - 1], &b = nodes[hi];
    if (x == a.x) return a.rgb;
    return interpolate(space, hsvWrap, (x - a.x) / (b.x - a.x), a.rgb, b.rgb);
}

float opacityAt(const std::vector<OpacityNode>& nodes, double x) {
    if (nodes.empty()) return 1.f;
    if (x <= nodes.front().x) return nodes.front().a;
    if (x >= nodes.back().x) return nodes.back().a;
    const std::size_t hi = upperIndex(nodes, x);
    const OpacityNode &a = nodes[hi - 1], &b = nodes[hi];
    return float(shaped(a.a, b.a, (x - a.x) / (b.x - a.x), a.midpoint, a.sharpness));
}

std::vector<ControlPoint> linearise(const ColourRamp& colour, const std::vector<OpacityNode>& opacity, float tolerance) {
    auto exact = [&](double x) {
        const Rgb c = colour.at(x);
        return Rgba{c[0], c[1], c[2], opacityAt(opacity, x)};
    };
    // Jumps: a Step map's nodes, and opacity steps (sharpness 1) at their midpoints. Each becomes
    // a point just below and one at the jump, so straight segments never smear it.
    std::vector<double> xs, jumps;
    for (const auto& n : colour.nodes) xs.push_back(n.x);
    for (const auto& n : opacity) xs.push_back(n.x);
    if (colour.space == ColourSpace::Step)
        for (std::size_t i = 0; i + 1 < colour.nodes.size(); ++i) jumps.push_back(std::nextafter(colour.nodes[i].x, HUGE_VAL));
    for (std::size_t i = 0; i + 1 < opacity.size(); ++i)
        if (opacity[i].sharpness > 0.99f) {
            const double mid = opacity[i].x + std::clamp(double(opacity[i].midpoint), 1e-5, 1.0 - 1e-5) * (opacity[i + 1].x - opacity[i].x);
            jumps.push_back(mid);
            jumps.push_back(std::nextafter(mid, -HUGE_VAL));
        }
    xs.insert(xs.end(), jumps.begin(), jumps.end());
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    if (xs.empty()) return {};

    std::vector<ControlPoint> out;
    auto close = [&](const Rgba& p, const Rgba& q) {
        return std::abs(p.r - q.r) <= tolerance && std::abs(p.g - q.g) <= tolerance && std::abs(p.b - q.b) <= tolerance &&
               std::abs(p.a - q.a) <= tolerance;
    };
    // Bisects [a, b] until the segment between its ends is within the tolerance at 7 samples.
    auto refine = [&](auto&& self, double a, const Rgba& ca, double b, const Rgba& cb, int depth) -> void {
        bool fits = true;
        for (int k = 1; k < 8 && fits; ++k) {
            const double t = k / 8.0;
            const Rgba lin{ca.r + (cb.r - ca.r) * float(t), ca.g + (cb.g - ca.g) * float(t), ca.b + (cb.b - ca.b) * float(t),
                           ca.a + (cb.a - ca.a) * float(t)};
            fits = close(lin, exact(a + (b - a) * t));
        }
        if (fits || depth >= 16) return;
        const double m = 0.5 * (a + b);
        const Rgba cm = exact(m);
        self(self, a, ca, m, cm, depth + 1);
        out.push_back({m, cm});
        self(self, m, cm, b, cb, depth + 1);
    };
    Rgba previous = exact(xs.front());
    out.push_back({xs.front(), previous});
    for (std::size_t i = 1; i < xs.size(); ++i) {
        const Rgba next = exact(xs[i]);
        // Across a jump (two points a hair apart) there is nothing to refine.
        if (xs[i] - xs[i - 1] > 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(xs[i])))
            refine(refine, xs[i - 1], previous, xs[i], next, 0);
        out.push_back({xs[i], next});
        previous = next;
    }
    return out;
}

const std::vector<ColourMap>& ColourMap::all() {
    static const std::vector<ColourMap> maps = [] {
        std::vector<ColourMap> out;
        QFile file(QStringLiteral(":/tfdesigner/colourmaps/paraview-5.11.json"));
        if (!file.open(QIODevice::ReadOnly)) return out;
        for (const auto& v : QJsonDocument::fromJson(file.readAll()).array()) {
            const QJsonObject o = v.toObject();
            ColourMap map;
            map.name = o.value("Name").toString();
            // "Viridis (matplotlib)" -> "viridis", "Cool to Warm (Extended)" -> "cool-to-warm-extended"
            QString slug = map.name.toLower();
            slug.remove(QStringLiteral("(matplotlib)"));
            slug.replace(QRegularExpression(QStringLiteral("[^a-z0-9]+")), QStringLiteral("-"));
            map.id = slug.remove(QRegularExpression(QStringLiteral("^-+|-+$")));
            map.creator = o.value("Creator").toString();
            map.source = o.value("Source").toString();
            map.licence = o.value("License").toString();
            map.ramp.space = colourSpaceByName(o.value("ColorSpace").toString()).value_or(ColourSpace::RGB);
            const QJsonArray rgb = o.value("RGBPoints").toArray();
            for (qsizetype i = 0; i + 3 < rgb.size(); i += 4)
                map.ramp.nodes.push_back(
                    {rgb[i].toDouble(), {float(rgb[i + 1].toDouble()), float(rgb[i + 2].toDouble()), float(rgb[i + 3].toDouble())}});
            if (map.ramp.nodes.size() < 2) continue;
            // Over [0, 1], whatever range ParaView stored it for.
            const double lo = map.ramp.nodes.front().x, span = map.ramp.nodes.back().x - lo;
            for (auto& n : map.ramp.nodes) n.x = span > 0 ? (n.x - lo) / span : 0.0;
            out.push_back(std::move(map));
        }
        return out;
    }();
    return maps;
}

const ColourMap* ColourMap::byId(const QString& id) {
    for (const ColourMap& m : all())
        if (m.id == id || m.name.compare(id, Qt::CaseInsensitive) == 0) return &m;
    return nullptr;
}

ValueRange visibleRange(const TransferFunction1D& tf) {
    const auto& pts = tf.points();
    // A point with opacity is visible from the point before it (the ramp up) to the one after.
    std::optional<double> lo, hi;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (!(pts[i].colour.a > 0.f)) continue;
        if (!lo) lo = i == 0 ? tf.range().min : pts[i - 1].value;
        hi = i + 1 == pts.size() ? tf.range().max : pts[i + 1].value;
    }
    if (!lo || !hi || !(*hi > *lo)) return tf.range();
    return {*lo, *hi};
}

QImage colourMapStrip(const ColourMap& map, QSize size) {
    QImage image(size, QImage::Format_RGB32);
    for (int x = 0; x < size.width(); ++x) {
        const Rgb c = map.at(size.width() > 1 ? double(x) / (size.width() - 1) : 0.0);
        const QRgb rgb = qRgb(int(std::lround(c[0] * 255)), int(std::lround(c[1] * 255)), int(std::lround(c[2] * 255)));
        for (int y = 0; y < size.height(); ++y) image.setPixel(x, y, rgb);
    }
    return image;
}

TransferFunction1D recoloured(const TransferFunction1D& tf, const ColourMap& map) {
    const ValueRange r = visibleRange(tf);
    ColourRamp ramp = map.ramp;
    for (auto& n : ramp.nodes) n.x = r.min + n.x * r.span();
    std::vector<double> xs;
    for (const ControlPoint& p : linearise(ramp, {})) xs.push_back(p.value);
    for (const ControlPoint& p : tf.points()) xs.push_back(p.value);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    std::vector<ControlPoint> points;
    for (double x : xs) {
        const Rgb c = ramp.at(x);
        points.push_back({x, {c[0], c[1], c[2], tf.evaluate(x).a}});
    }
    TransferFunction1D out = tf;
    out.setPoints(std::move(points));
    return out;
}

}  // namespace tfd
