// The 2D TF kind against its definitions and against the reason it exists: widgets' opacity by
// hand, the documented JSON read as written, the classification a table over value and gradient
// magnitude from the derived data, and an analytic volume with a false boundary (a bright core
// touching the background, its blurred edge passing through a middle material's value): a 1D TF
// on the middle value lights the false shell, a 2D rectangle at that value and low gradient does
// not.
#include "Histogram2D.h"
#include "Tf2dFileFormats.h"
#include "TransferFunction2D.h"
#include "WidgetVisibility.h"

#include "tfd/CpuRenderer.h"
#include "tfd/Derivatives.h"
#include "tfd/Occlusion.h"
#include "tfd/SlicerVolumeProperty.h"
#include "tfd/TfFileFormat.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include "Numeric.h"
#include "Shells.h"

#include <QTest>

#include <cmath>

using namespace tfd;
using tfd::test::phi;
using namespace tfd::tf2d;

namespace {

// A slab of 100 (x from 6 to 22) and a sphere of 200 (centre x 44, radius 12) in a background of
// 0, every edge blurred by a Gaussian of 1.5 voxels.
std::shared_ptr<Volume> falseBoundaryVolume() {
    const int n = 64;
    const double sigma = 1.5;
    auto v = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
    auto& f = v->addField(QStringLiteral("phantom"), ScalarType::Float32);
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double slab = 100.0 * phi((x - 6.0) / sigma) * phi((22.0 - x) / sigma) * phi((y - 12.0) / sigma) * phi((52.0 - y) / sigma) *
                                    phi((z - 12.0) / sigma) * phi((52.0 - z) / sigma);
                const double r = std::sqrt((x - 44.0) * (x - 44.0) + (y - 32.0) * (y - 32.0) + (z - 32.0) * (z - 32.0));
                const double sphere = 200.0 * phi((12.0 - r) / sigma);
                f.as<float>()[v->index(x, y, z)] = float(slab + sphere);
            }
    f.invalidateStatistics();
    return v;
}

Widget rectangle(double x0, double x1, double y0, double y1, float opacity, float falloff = 0.f) {
    Widget w;
    w.shape = Widget::Shape::Rectangle;
    w.x0 = x0, w.x1 = x1, w.y0 = y0, w.y1 = y1;
    w.colour = {1.f, 0.8f, 0.6f, opacity};
    w.falloff = falloff;
    return w;
}

// Lit pixels (not the background) in the image's columns [c0, c1).
int litColumns(const QImage& image, int c0, int c1) {
    int lit = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = c0; x < c1; ++x) lit += qGray(image.pixel(x, y)) > 40;
    return lit;
}

}  // namespace

class TestTf2d : public QObject {
    Q_OBJECT

private slots:
    // Issue 26, "Make visible" on a 2D widget. Each bin's visibility goes to the widgets by their
    // opacity at its centre: four bins worked by hand.
    void widgetSharesSplitEachBinByOpacity() {
        VisibilityHistogram h = VisibilityHistogram::binned(QStringLiteral("value"), {0, 100}, 2, QStringLiteral("g"), {0, 1}, 2);
        h.bins = {1.0, 2.0, 4.0, 8.0};  // row j = 0 (g 0.25): x 25, 75; row 1 (g 0.75): x 25, 75
        TransferFunction2D tf;
        tf.setWidgets({rectangle(0, 50, 0, 1, 0.5f), rectangle(0, 100, 0.5, 1, 0.5f)});
        const std::vector<double> shares = widgetShares(tf, h, {0, 100}, {0, 1});
        QCOMPARE(int(shares.size()), 2);
        // A: bin (25, 0.25) alone, half of (25, 0.75); B: the other half and (75, 0.75). (75, 0.25)
        // is no widget's.
        QVERIFY(std::abs(shares[0] - 3.0 / 15.0) < 1e-12);
        QVERIFY(std::abs(shares[1] - 10.0 / 15.0) < 1e-12);
        const TransferFunction2D scaled = scaledWidgets(tf, {4.0, 0.5});
        QCOMPARE(scaled.widgets()[0].colour.a, 1.f);  // clamped
        QCOMPARE(scaled.widgets()[1].colour.a, 0.25f);
        QCOMPARE(scaled.widgets()[1].x1, 100.0);  // the place and shape kept
    }

    // The two nested shells (tests/support/Shells.h) over value x gradient magnitude, a widget
    // each: the outer one opaque hides the inner; "Make visible" on the inner widget shows it.
    void makeVisibleOnAWidgetShowsTheInnerShell() {
        using namespace tfd::test::shells;
        const std::shared_ptr<const Volume> v = nestedShells();
        DerivedData store;
        store.reset(v);
        TransferFunction2D tf;
        Widget outer = rectangle(kOuter - 30, kOuter + 30, 0, 1e6, 0.9f), inner = rectangle(kInner - 30, kInner + 30, 0, 1e6, 0.9f);
        outer.colour = {0.2f, 0.3f, 1.f, 0.9f};
        inner.colour = {1.f, 0.1f, 0.1f, 0.9f};
        tf.setWidgets({outer, inner});
        tf.prepare({v, &store, nullptr});
        const auto x = tf.rangeOf(tf.x(), *v, &store), y = tf.rangeOf(tf.y(), *v, &store);
        QVERIFY(x && y);
        ViewState view;
        view.camera.azimuth = 0.f;
        view.camera.elevation = 0.f;
        const VisibilityEvaluator evaluate = makeVisibilityEvaluator(v, &store, view, QSize(96, 96));
        QString error;
        const auto design = makeWidgetVisible(tf, 1, *x, *y, evaluate, nullptr, &error);
        QVERIFY2(design, qPrintable(error));
        qInfo("inner widget's share %.4f -> %.4f in %d evaluations (outer %.4f -> %.4f)", design->before, design->after, design->evaluations,
              design->sharesBefore[0], design->sharesAfter[0]);
        QVERIFY(design->before < 0.01);
        QVERIFY(design->after > 0.5);
        // The shares are the measured ones: the TF made, measured again, gives the same.
        QVERIFY(std::abs(widgetShares(design->tf, evaluate(design->tf, nullptr), *x, *y)[1] - design->after) < 1e-9);
        // Only opacities change: the outer lowered (not removed), the inner kept or raised.
        QVERIFY(design->tf.widgets()[0].colour.a > 0.f && design->tf.widgets()[0].colour.a < 0.9f);
        QVERIFY(design->tf.widgets()[1].colour.a >= 0.9f - 1e-6f);
        QCOMPARE(design->tf.widgets()[0].x0, outer.x0);
        // The picture: red inside the inner shell's silhouette after, blue before.
        RenderOptions options;
        options.size = QSize(128, 128);
        options.background = Qt::black;
        const QImage was = renderVolume(*v, tf, view, options, nullptr, &store), now = renderVolume(*v, design->tf, view, options, nullptr, &store);
        const double pixelsPerMm = 64.0 / VolumeFrame(*v).radius;
        auto at = [&](const QImage& image, double radiusMm) { return image.pixelColor(64 + int(radiusMm * pixelsPerMm), 64); };
        for (double r : {0.0, 5.0, 9.0}) {
            QVERIFY2(at(was, r).blue() > at(was, r).red(), qPrintable(QString::number(r)));
            QVERIFY2(at(now, r).red() > at(now, r).blue(), qPrintable(QStringLiteral("r %1: %2").arg(r).arg(at(now, r).name())));
        }
        QVERIFY(at(now, 19.0).blue() > at(now, 19.0).red());
        // No widget selected, or nothing to measure: refused, saying why.
        QVERIFY(!makeWidgetVisible(tf, 2, *x, *y, evaluate, nullptr, &error));
        QVERIFY2(error.contains(QStringLiteral("widget")), qPrintable(error));
    }

    void initTestCase() {
        registerKind();
        registerFileFormats();
    }

    void widgetsFollowTheirDefinitions() {
        const Widget r = rectangle(10, 20, 0, 4, 0.8f);
        QCOMPARE(r.opacityAt(15, 2), 0.8f);
        QCOMPARE(r.opacityAt(9.9, 2), 0.f);
        QCOMPARE(r.opacityAt(15, 4.1), 0.f);
        const Widget soft = rectangle(10, 20, 0, 4, 0.8f, 0.5f);     // ramps over the outer half
        QVERIFY(std::abs(soft.opacityAt(11.25, 2) - 0.4f) < 1e-5f);  // t = 0.75 -> (1 - 0.75) / 0.5
        QCOMPARE(soft.opacityAt(15, 2), 0.8f);

        Widget t;
        t.shape = Widget::Shape::Triangle;
        t.centreX = 100, t.halfWidth = 20, t.y0 = 0, t.y1 = 50;
        t.colour.a = 0.6f;
        QCOMPARE(t.opacityAt(100, 0), 0.f);    // zero wide at zero gradient
        QCOMPARE(t.opacityAt(119, 50), 0.6f);  // halfWidth wide at the top of its band
        QCOMPARE(t.opacityAt(111, 25), 0.f);   // half as wide half way up: 10
        QCOMPARE(t.opacityAt(109, 25), 0.6f);
        QCOMPARE(t.opacityAt(100, 51), 0.f);  // above its band

        Widget g;
        g.shape = Widget::Shape::Gaussian;
        g.centreX = 0, g.centreY = 0, g.sigmaX = 2, g.sigmaY = 10;
        g.colour.a = 1.f;
        QVERIFY(std::abs(g.opacityAt(2, 0) - std::exp(-0.5f)) < 1e-6f);
        QVERIFY(std::abs(g.opacityAt(0, 10) - std::exp(-0.5f)) < 1e-6f);
        // In the plane of aspect 5 (y units per x unit) sigmas 2 and 20 are axes 2 and 4 long.
        // Turned by 90 degrees the long one lies along x: 4 x units is one sigma.
        g.sigmaY = 20;
        g.angleDegrees = 90;
        QVERIFY(std::abs(g.opacityAt(4, 0, 5.0) - std::exp(-0.5f)) < 1e-5f);
        // Turned by 45 degrees the long axis points along (-1, 1) of that plane, (1, -5) in data
        // units: there d^2 = (sqrt 2 / 4)^2; across it, at (1, 5), d^2 = (sqrt 2 / 2)^2.
        g.angleDegrees = 45;
        const float along = g.opacityAt(1, -5, 5.0), across = g.opacityAt(1, 5, 5.0);
        QVERIFY2(std::abs(along - std::exp(-0.0625f)) < 1e-5f, qPrintable(QString::number(along)));
        QVERIFY2(std::abs(across - std::exp(-0.25f)) < 1e-5f, qPrintable(QString::number(across)));
        QCOMPARE(g.opacityAt(100, 0), 0.f);  // beyond 3 sigma
    }

    void theDocumentedFormReadsAsWritten() {
        // As docs/TF2D.md writes it (no raw string: moc reads this file).
        const QByteArray text =
            "{\"kind\": \"tf2d\", \"attributes\": [\"value\", \"gradient-magnitude\"], \"widgets\": ["
            "{\"shape\": \"rectangle\", \"value\": [80, 120], \"gradient\": [0, 5], \"color\": [1, 0.5, 0], \"opacity\": 0.7},"
            "{\"shape\": \"triangle\", \"value\": 150, \"halfWidth\": 30, \"gradient\": [10, 60], \"color\": [0, 0, 1], \"opacity\": 0.4},"
            "{\"shape\": \"gaussian\", \"centre\": [200, 20], \"sigma\": [5, 4], \"angle\": 30, \"color\": [0, 1, 0], \"opacity\": 0.9}]}";
        QString error;
        const auto tf = TransferFunction::fromJson(QJsonDocument::fromJson(text).object(), &error);
        QVERIFY2(tf, qPrintable(error));
        const auto* two = dynamic_cast<const TransferFunction2D*>(tf.get());
        QVERIFY(two);
        QCOMPARE(int(two->widgets().size()), 3);
        const Rgba a = two->evaluate(100, 2);
        QVERIFY(std::abs(a.a - 0.7f) < 1e-6f && a.r == 1.f && std::abs(a.g - 0.5f) < 1e-6f);
        QCOMPARE(two->evaluate(150, 9).a, 0.f);  // below the triangle's band
        QVERIFY(two->evaluate(150, 30).a > 0.39f);
        QVERIFY(std::abs(two->evaluate(200, 20).a - 0.9f) < 1e-6f);
        // Written back and read again: the same TF.
        const auto again = TransferFunction::fromJson(tf->toJson(), &error);
        QVERIFY2(again && again->equals(*tf), qPrintable(error));
        // Bad content is named.
        QJsonObject bad = QJsonDocument::fromJson(text).object();
        QJsonArray widgets = bad["widgets"].toArray();
        QJsonObject w = widgets[1].toObject();
        w["halfWidth"] = -1;
        widgets[1] = w;
        bad["widgets"] = widgets;
        QVERIFY(!TransferFunction::fromJson(bad, &error));
        QVERIFY2(error.contains(QStringLiteral("Widget 2")), qPrintable(error));
    }

    void classifiesIntoATableOverValueAndGradient() {
        const std::shared_ptr<const Volume> v = falseBoundaryVolume();
        TransferFunction2D tf;
        tf.setWidgets({rectangle(80, 120, 0, 8, 0.9f)});
        // Before its gradient is computed: a refusal that says so.
        DerivedData store;
        store.reset(v);
        const Classification before = tf.classification({*v, &store});
        QVERIFY(!before.isDrawable());
        QVERIFY2(before.refusal().contains(QStringLiteral("tf2d")) && before.refusal().contains(QStringLiteral("gradient")),
                 qPrintable(before.refusal()));
        tf.prepare({v, &store, nullptr});
        QVERIFY(store.find(derived::gradientMagnitudeKey(0, TransferFunction2D::kDefaultKernel)));
        const Classification c = tf.classification({*v, &store});
        const auto* t = c.as<Table2D>();
        QVERIFY2(t, qPrintable(c.refusal()));
        QCOMPARE(t->width, TransferFunction2D::kDefaultWidth);
        QVERIFY(t->y.derived);
        QCOMPARE(t->x.range, v->primary().range());
        // The entry at value 100 and the lowest gradient row is the rectangle's; high rows are not.
        const int i = int((100.0 - t->x.range.min) / t->x.range.span() * t->width);
        QVERIFY(t->at(i, 0).a > 0.85f);
        QCOMPARE(t->at(i, t->height - 1).a, 0.f);
    }

    void aRectangleAtLowGradientSkipsTheFalseBoundary() {
        const std::shared_ptr<const Volume> v = falseBoundaryVolume();
        DerivedData store;
        store.reset(v);
        // 1D: a band around 100.
        TransferFunction1D one(v->primary().range(), 512);
        const Rgba c{1.f, 0.8f, 0.6f, 0.f};
        one.setPoints({{75, c}, {90, {c.r, c.g, c.b, 0.6f}}, {110, {c.r, c.g, c.b, 0.6f}}, {125, c}});
        // 2D: the same band, only where the gradient is low (the slab's interior).
        TransferFunction2D two;
        two.setWidgets({rectangle(75, 125, 0, 6, 0.6f, 0.3f)});
        two.prepare({v, &store, nullptr});
        ViewState view;
        view.camera.azimuth = 0;
        view.camera.elevation = 0;
        view.camera.perspective = false;
        RenderOptions options;
        options.size = QSize(128, 128);
        options.background = Qt::black;
        options.preIntegrated = false;
        QString error;
        const QImage a = renderVolume(*v, one, view, options, nullptr, &store, &error),
                     b = renderVolume(*v, two, view, options, nullptr, &store, &error);
        QVERIFY2(!a.isNull() && !b.isNull(), qPrintable(error));
        a.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/false-boundary-1d.png"));
        b.save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/false-boundary-2d.png"));
        // Seen from the front the slab (x 6..22 of 64) projects left of the image's centre, the
        // sphere (centred at x 44) right of it.
        const int slab1 = litColumns(a, 0, 56), slab2 = litColumns(b, 0, 56);
        const int shell1 = litColumns(a, 56, 128), shell2 = litColumns(b, 56, 128);
        qInfo("slab: %d px (1D), %d px (2D); false shell: %d px (1D), %d px (2D)", slab1, slab2, shell1, shell2);
        QVERIFY(slab1 > 150 && slab2 * 2 > slab1);                            // the true material in both (the 2D TF drops its edges)
        QVERIFY(shell1 > 400);                                                // the 1D TF lights the sphere's blurred edge
        QVERIFY2(shell2 * 20 < shell1, qPrintable(QString::number(shell2)));  // the 2D TF does not
    }

    void theHistogramHoldsTheArches() {
        const std::shared_ptr<const Volume> v = falseBoundaryVolume();
        DerivedData store;
        store.reset(v);
        const TransferFunction2D tf;
        const Histogram2D h = Histogram2D::compute(v, &store, tf, 128, 64);
        QCOMPARE(h.x, v->primary().range());
        QVERIFY(h.y.min == 0.0 && h.y.max > 10.0);
        // Materials at zero gradient; the sphere's edge passes 100 with a high gradient (about
        // 200 / (1.5 sqrt(2 pi)) = 53 per mm at its midpoint, smoothed by the kernel).
        // (The slab's interior is a hair under 100 and the sphere's under 200: count the bins around.)
        const auto near = [&](double value) {
            std::uint64_t sum = 0;
            for (int i = h.binX(value - 1.5); i <= h.binX(value); ++i) sum += h.count(i, 0);
            return sum;
        };
        QVERIFY(h.count(h.binX(0), 0) > 10000);
        QVERIFY2(near(100) > 1000, qPrintable(QString::number(near(100))));
        QVERIFY2(near(200) > 1000, qPrintable(QString::number(near(200))));
        std::uint64_t high = 0;
        // Values 80..120 lie in a shell about 0.75 voxels thick at r = 12: some 1400 voxels, most
        // of them steeper than 25 per mm. The slab's edges (steepness 100 / (1.5 sqrt(2 pi)) = 27)
        // add a few.
        for (int j = h.binY(25); j < h.height; ++j)
            for (int i = h.binX(80); i <= h.binX(120); ++i) high += h.count(i, j);
        QVERIFY2(high > 500, qPrintable(QString::number(high)));
        // The derivatives went into the store: a 2D TF on the same volume finds them.
        QVERIFY(store.find(derived::gradientMagnitudeKey(0, TransferFunction2D::kDefaultKernel)));
        QCOMPARE(h.image().size(), QSize(128, 64));
    }

    // ParaView 5.11's own files (written by its pvbatch: a wavelet with two 2D TF boxes, as XML
    // state and as Python state) read as the two rectangles ParaView holds.
    void paraViewsStateFilesReadAsItWroteThem_data() {
        QTest::addColumn<QString>("file");
        QTest::newRow("xml state") << QStringLiteral("paraview-5.11-wavelet-two-boxes.pvsm");
        QTest::newRow("python state") << QStringLiteral("paraview-5.11-wavelet-two-boxes.py");
    }

    void paraViewsStateFilesReadAsItWroteThem() {
        QFETCH(QString, file);
        const QString path = QStringLiteral(TFD_SOURCE_DIR "/plugins/tf2d/tests/data/") + file;
        const auto formats = TfFileFormat::forPath(path);
        QVERIFY(!formats.empty());
        const TfFileFormat* format = &formats.front();
        QCOMPARE(format->name, QStringLiteral("paraview-2d"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QString error;
        const auto tf = format->read(f.readAll(), {}, &error);
        QVERIFY2(tf, qPrintable(error));
        const auto* two = dynamic_cast<const TransferFunction2D*>(tf.get());
        QVERIFY(two);
        QCOMPARE(two->y().kind, Attribute::Kind::GradientMagnitude);
        QCOMPARE(two->kernel(), 0.0);
        QCOMPARE(int(two->widgets().size()), 2);
        const Widget& a = two->widgets()[0];
        const Widget& b = two->widgets()[1];
        QCOMPARE(a.shape, Widget::Shape::Rectangle);
        QCOMPARE(a.x0, 40.0);
        QCOMPARE(a.x1, 140.0);
        QCOMPARE(a.y1, 10.0);
        QCOMPARE(a.colour.a, 0.5f);
        QCOMPARE(b.x0, 150.0);
        QCOMPARE(b.y0, 20.0);
        QCOMPARE(b.y1, 50.0);
        QCOMPARE(b.colour.b, 1.f);
        QCOMPARE(b.colour.a, 0.8f);
        // Written back as ParaView's Python, it reads the same.
        const auto script = writeParaViewPython(*two, &error);
        QVERIFY2(script, qPrintable(error));
        QVERIFY(script->contains("GetTransferFunction2D(array)"));
        const auto back = readParaViewPython(*script, &error);
        QVERIFY2(back && back->equals(*two), qPrintable(error));
    }

    void paraViewGetsWhatABoxHoldsAndBadFilesAreNamed() {
        TransferFunction2D tf;
        Widget triangle;
        tf.setWidgets({rectangle(0, 10, 0, 5, 0.5f), triangle});
        QString error;
        QVERIFY(!writeParaViewPython(tf, &error));
        QVERIFY2(error.contains(QStringLiteral("widget 2 is a triangle")), qPrintable(error));
        tf.setWidgets({rectangle(0, 10, 0, 5, 0.5f, 0.2f)});
        QVERIFY(!writeParaViewPython(tf, &error));
        QVERIFY2(error.contains(QStringLiteral("falloff")), qPrintable(error));
        tf.setAttributes({Attribute::Kind::Value, 0}, {Attribute::Kind::SecondDerivative, 0});
        QVERIFY(!writeParaViewPython(tf, &error));
        QVERIFY2(error.contains(QStringLiteral("second-derivative")), qPrintable(error));
        // Truncated XML, boxes that are not eight numbers each, a state without a 2D TF.
        QVERIFY(!readParaViewState("<ServerManagerState><Proxy type=\"TransferFunction2D\"><Property name=\"Boxes\">", &error));
        QVERIFY2(error.contains(QStringLiteral("XML")), qPrintable(error));
        QVERIFY(!readParaViewPython("tf.Boxes = [1, 2, 3]", &error));
        QVERIFY2(error.contains(QStringLiteral("multiple of 8")), qPrintable(error));
        QVERIFY(!readParaViewPython("tf.Boxes = [0, 0, -1, 1, 1, 1, 1, 1]", &error));
        QVERIFY2(error.contains(QStringLiteral("box 1")), qPrintable(error));
        QVERIFY(!readParaViewState("<ServerManagerState/>", &error));
        QVERIFY2(error.contains(QStringLiteral("no 2D")), qPrintable(error));
    }

    // The plugin registers 3D Slicer's formats with the gradient opacity, asked before the host's
    // 1D ones: a file whose gradient opacity does something reads as a separable 2D TF and is
    // written back as the same 1D TF and gradient opacity.
    void slicersGradientOpacityIsASeparableTf() {
        for (const auto layout : {SlicerVolumeProperty::Layout::Vp, SlicerVolumeProperty::Layout::Json}) {
            const auto formats = TfFileFormat::byName(layout == SlicerVolumeProperty::Layout::Vp ? QStringLiteral("slicer-vp")
                                                                                                 : QStringLiteral("slicer-json"));
            QVERIFY(!formats.empty());
            const TfFileFormat& format = formats.front();
            QCOMPARE(format.kind, TransferFunction2D::kindName());
            QCOMPARE(format.priority, 1);
            TransferFunction1D value({0, 255}, 256);
            value.setPoints({{50, {1, 0, 0, 0}}, {200, {1, 1, 0, 0.8f}}});
            const GradientOpacityCurve gradient{{0.0, 0.f}, {20.0, 1.f}};
            QString error;
            const auto tf = format.read(SlicerVolumeProperty::write(value, layout, &gradient), TfReadOptions{ValueRange{0, 255}, {}}, &error);
            QVERIFY2(tf, qPrintable(error));
            const auto* two = dynamic_cast<const TransferFunction2D*>(tf.get());
            QVERIFY(two && two->separable());
            // Opacity is the product: half way up the gradient ramp, half the value's opacity.
            const Rgba at = two->evaluate(200, 10);
            QVERIFY2(std::abs(at.a - 0.4f) < 1e-4f, qPrintable(QString::number(at.a)));
            QVERIFY(format.canWrite(*tf, nullptr));
            const auto bytes = format.write(*tf, {}, &error);
            QVERIFY2(bytes, qPrintable(error));
            GradientOpacityCurve back;
            const auto valueBack = SlicerVolumeProperty::read(*bytes, layout, ValueRange{0, 255}, &error, &back);
            QVERIFY2(valueBack && valueBack->equals(value), qPrintable(error));
            QCOMPARE(back, gradient);
            // A gradient opacity that changes nothing reads as the 1D TF.
            const auto plain = format.read(SlicerVolumeProperty::write(value, layout), TfReadOptions{ValueRange{0, 255}, {}}, &error);
            QVERIFY(plain && plain->kind() == TransferFunction1D::kindName());
            // With widgets it is more than Slicer holds.
            TransferFunction2D more = *two;
            more.setWidgets({rectangle(0, 10, 0, 5, 0.5f)});
            QVERIFY(!format.write(more, {}, &error));
            QVERIFY2(error.contains(QStringLiteral("separable")), qPrintable(error));
        }
    }

    // Value x occlusion (the occlusion spectrum): a dense core and a thin shell of one value; a
    // rectangle over the high-occlusion half of the axis shows the core and not the shell.
    void valueByOcclusionClassifiesTheCoreAndNotTheShell() {
        const int n = 44;
        auto v = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
        auto* data = v->addField(QStringLiteral("value"), ScalarType::Int16).as<std::int16_t>();
        std::vector<int> label(v->voxelCount(), 0);
        for (int z = 0; z < n; ++z)
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    const double core = std::hypot(x - 11.0, y - 22.0, z - 22.0), shell = std::hypot(x - 32.0, y - 22.0, z - 22.0);
                    const std::size_t i = v->index(x, y, z);
                    label[i] = core <= 8.5 ? 1 : shell >= 7.0 && shell <= 8.5 ? 2 : 0;
                    data[i] = std::int16_t(label[i] ? 1000 : 0);
                }
        const auto parsed = Attribute::parse(QStringLiteral("occlusion"));
        QVERIFY(parsed && parsed->kind == Attribute::Kind::Occlusion && parsed->isDerived());
        QCOMPARE(parsed->name(), QStringLiteral("occlusion"));
        TransferFunction2D tf;
        tf.setAttributes({Attribute::Kind::Value, 0}, *parsed);
        tf.setWidgets({rectangle(900, 1100, 0.38, 1.02, 1.f)});
        DerivedData store;
        store.reset(v);
        QVERIFY(!tf.classification({*v, &store}).isDrawable());  // not computed yet: refused, with the reason
        tf.prepare({v, &store, nullptr});
        QVERIFY(store.find<DerivedField>(derived::occlusionKey(0)));
        const Classification c = tf.classification({*v, &store});
        const auto* table = c.as<Table2D>();
        QVERIFY(table);
        QCOMPARE(table->y.range.min, 0.0);
        QCOMPARE(table->y.range.max, 1.0);
        int core = 0, coreShown = 0, shell = 0, shellShown = 0;
        for (std::size_t i = 0; i < v->voxelCount(); ++i) {
            const bool shown = tf.evaluate(v->primary().value(i), table->y.valueAt(*v, i)).a > 0.5f;
            if (label[i] == 1) ++core, coreShown += shown;
            if (label[i] == 2) ++shell, shellShown += shown;
        }
        int direct = 0;
        const auto occ = store.find<DerivedField>(derived::occlusionKey(0));
        for (std::size_t i = 0; i < v->voxelCount(); ++i) direct += label[i] == 1 && occ->value(i) >= 0.4f;
        qInfo("value x occlusion rectangle: core %d of %d (%d directly), shell %d of %d", coreShown, core, direct, shellShown, shell);
        QVERIFY(coreShown >= 0.9 * core);
        QVERIFY(shellShown <= 0.02 * shell);
        // The joint histogram over value x occlusion.
        const Histogram2D h = Histogram2D::compute(v, &store, tf, 32, 32);
        QCOMPARE(h.y.max, 1.0);
        // An axis that names its radius reads its own field, beside the document's one: the
        // rectangle at radius 8 still shows the core (9 voxels across) and not the shell.
        const auto wide = Attribute::parse(QStringLiteral("occlusion:8"));
        QVERIFY(wide && wide->kind == Attribute::Kind::Occlusion && wide->radius == 8);
        QCOMPARE(wide->name(), QStringLiteral("occlusion:8"));
        QVERIFY(!Attribute::parse(QStringLiteral("occlusion:0")) && !Attribute::parse(QStringLiteral("occlusion:33")));
        TransferFunction2D at8;
        at8.setAttributes({Attribute::Kind::Value, 0}, *wide);
        at8.setWidgets({rectangle(900, 1100, 0.3, 1.02, 1.f)});
        QVERIFY(!at8.classification({*v, &store}).isDrawable());
        QVERIFY(at8.classification({*v, &store}).refusal().contains(QLatin1String("radius 8")));
        at8.prepare({v, &store, nullptr});
        const auto own = store.find<DerivedField>(derived::occlusionKey(0, 8));
        QVERIFY(own && own != store.find<DerivedField>(derived::occlusionKey(0)));
        QCOMPARE(store.find<DerivedField>(derived::occlusionKey(0))->meta.value("radius").toInt(), 4);
        const auto table8 = at8.classification({*v, &store});
        QVERIFY(table8.isDrawable());
        int core8 = 0, shell8 = 0;
        for (std::size_t i = 0; i < v->voxelCount(); ++i) {
            const bool shown = at8.evaluate(v->primary().value(i), table8.as<Table2D>()->y.valueAt(*v, i)).a > 0.5f;
            core8 += label[i] == 1 && shown;
            shell8 += label[i] == 2 && shown;
        }
        qInfo("at radius 8: core %d of %d, shell %d of %d", core8, core, shell8, shell);
        QVERIFY(core8 >= 0.5 * core);
        QVERIFY(shell8 <= 0.02 * shell);
        // Written and read back with its radius.
        QString error;
        const auto back = TransferFunction2D::fromJson2D(at8.toJson(), &error);
        QVERIFY2(back && back->equals(at8), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestTf2d)
#include "test_tf2d.moc"
