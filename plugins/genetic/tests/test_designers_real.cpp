// The automatic designers on real scans: mricron's ch2 T1 MRI (Debian's mricron-data) and a
// Philips head-phantom CT (tests/data/real/ct-philips-head-5mm, 512 x 512 x 28, 0.45 x 0.45 x 5 mm).
//
// Boundary emphasis must find boundaries that mean something there (checked against references
// computed here independently of the analysis: histogram modes, a line-profile fit, renders), and
// the gallery must show different looks, clean, each boundary alone at least once.
#include "BoundaryEmphasis.h"
#include "GalleryDesign.h"
#include "TransferFunction2D.h"
#include "tfd/CpuRenderer.h"
#include "tfd/DerivedData.h"
#include "tfd/Occlusion.h"
#include "tfd/VolumeIO.h"

#include "ImageCompare.h"
#include "TestData.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <QTest>

#include <cmath>
#include <map>

using namespace tfd;
using namespace tfd::genetic;
using namespace tfd::boundary;
using tfd::test::psnr;

namespace {

std::shared_ptr<Volume> open(const QString& path) {
    NullJobControl control;
    QString error;
    auto v = VolumeIO::open(path, control, &error);
    if (!v) qWarning("%s: %s", qPrintable(path), qPrintable(error));
    return v;
}

// The blur of one edge: f(x) = a + (b - a) Phi((x - x0) / sigma), fitted by least squares (a grid
// over x0 and sigma, a and b solved exactly for each), in samples.
double erfFitSigma(const std::vector<double>& f) {
    double best = 1e300, bestSigma = 0;
    const int n = int(f.size());
    for (double x0 = 2; x0 < n - 2; x0 += 0.05)
        for (double s = 0.3; s < 4.0; s += 0.02) {
            // f = a + (b - a) t: linear in (a, d = b - a).
            double st = 0, stt = 0, sf = 0, stf = 0;
            for (int i = 0; i < n; ++i) {
                const double t = 0.5 * std::erfc(-(i - x0) / (s * std::sqrt(2.0)));
                st += t;
                stt += t * t;
                sf += f[std::size_t(i)];
                stf += t * f[std::size_t(i)];
            }
            const double det = n * stt - st * st;
            if (std::abs(det) < 1e-12) continue;
            const double d = (n * stf - st * sf) / det, a = (sf - d * st) / n;
            double r = 0;
            for (int i = 0; i < n; ++i) {
                const double e = a + d * 0.5 * std::erfc(-(i - x0) / (s * std::sqrt(2.0))) - f[std::size_t(i)];
                r += e * e;
            }
            if (r < best) {
                best = r;
                bestSigma = s;
            }
        }
    return bestSigma;
}

// The CT skull's outer table, measured by hand as a radiologist would: along image rows through
// the middle slices, the first voxel above 300 HU from each side (skipping the head-rest at the
// image border) marks the air/bone edge; 14 samples outside to 2 inside are fitted with an erf.
// Returns the median sigma in mm.
double skullProfileSigma(const Volume& v) {
    const auto& d = v.dimensions();
    std::vector<double> sigmas;
    for (int z = d[2] / 2 - 4; z <= d[2] / 2 + 4; z += 2)
        for (int y = d[1] * 35 / 100; y < d[1] * 65 / 100; y += d[1] / 34) {
            auto value = [&](int x) { return v.primary().value(v.index(x, y, z)); };
            int left = -1, right = -1;
            for (int x = d[0] / 8; x < d[0] * 7 / 8 && left < 0; ++x)
                if (value(x) > 300) left = x;
            for (int x = d[0] * 7 / 8; x > d[0] / 8 && right < 0; --x)
                if (value(x) > 300) right = x;
            if (left < 16 || right < 0) continue;
            std::vector<double> a, b;
            for (int i = left - 14; i <= left + 2; ++i) a.push_back(value(i));
            for (int i = right + 14; i >= right - 2; --i) b.push_back(value(i));
            for (const auto& f : {a, b})
                if (f.back() - f.front() > 800) sigmas.push_back(erfFitSigma(f) * v.spacing()[0]);
        }
    if (sigmas.size() < 20) return -1;
    std::nth_element(sigmas.begin(), sigmas.begin() + std::ptrdiff_t(sigmas.size() / 2), sigmas.end());
    return sigmas[sigmas.size() / 2];
}

// The two largest count peaks between 60 and 140 in ch2: grey and white matter.
std::pair<double, double> greyAndWhite(const Volume& v) {
    const auto h = v.primary().histogram(256, {-0.5, 255.5});
    std::vector<int> peaks;
    for (int i = 61; i < 140; ++i)
        if (h[std::size_t(i)] >= h[std::size_t(i - 1)] && h[std::size_t(i)] > h[std::size_t(i + 1)] && h[std::size_t(i)] >= h[std::size_t(i - 3)] &&
            h[std::size_t(i)] >= h[std::size_t(i + 3)])
            peaks.push_back(i);
    std::sort(peaks.begin(), peaks.end(), [&](int x, int y) { return h[std::size_t(x)] > h[std::size_t(y)]; });
    if (peaks.size() < 2) return {-1, -1};
    return {std::min(peaks[0], peaks[1]), std::max(peaks[0], peaks[1])};
}

QImage visibleMask(const QImage& img, QRgb bg) {
    QImage m(img.size(), QImage::Format_Grayscale8);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const QRgb c = img.pixel(x, y);
            const int diff = std::max({std::abs(qRed(c) - qRed(bg)), std::abs(qGreen(c) - qGreen(bg)), std::abs(qBlue(c) - qBlue(bg))});
            m.setPixel(x, y, diff > 10 ? 255 : 0);
        }
    return m;
}

double iou(const QImage& a, const QImage& b) {
    int both = 0, either = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const bool p = qGray(a.pixel(x, y)) > 0, q = qGray(b.pixel(x, y)) > 0;
            both += p && q;
            either += p || q;
        }
    return either ? double(both) / either : 1.0;
}

struct GalleryRun {
    std::shared_ptr<const BoundaryAnalysis> analysis;
    genetic::GalleryAssembly assembly;
    ViewState view;
    std::shared_ptr<DerivedData> derived;  // the buried designs' occlusion
};

GalleryRun buildRun(const std::shared_ptr<const Volume>& shared, BoundaryColours colours) {
    const Volume& v = *shared;  // shared: runs are kept by volume
    const auto base = TransferFunction1D::defaultFor(v.primary(), v.modality);
    auto analysis = std::make_shared<BoundaryAnalysis>(BoundaryAnalysis::compute(v, base.range()));
    ViewState view;
    view.camera = Camera::home(v.direction());
    TfGenerationParameters gen;
    gen.colours = colours;
    gen.modality = v.modality;
    genetic::SelectionRules rules;
    // Grouped by what each candidate makes visible too (measured with its preview), as the app
    // and the CLI do.
    auto derived = std::make_shared<DerivedData>();
    derived->reset(shared);
    auto render = [&](const std::vector<std::shared_ptr<const TransferFunction>>& tfs, QSize size, std::vector<VisibilityHistogram>* visibility) {
        std::vector<QImage> out;
        const RenderOptions o = thumbnailOptions(v, size);
        for (const auto& tf : tfs) {
            QImage image;
            tf->prepare({shared, derived.get(), nullptr});
            if (visibility)
                visibility->push_back(measureVisibility(v, tf->classification({v, derived.get()}), view, o, nullptr, &image));
            else
                image = renderVolume(v, *tf, view, o, nullptr, derived.get());
            out.push_back(image);
        }
        return out;
    };
    auto assembly = genetic::GalleryAssembly::fresh(analysis, gen, rules, std::mt19937_64(2007), RenderOptions{}.background.rgb());
    assembly.allowBuried(v, 0);
    auto built = genetic::buildGallery(std::move(assembly), QSize(128, 128), render);
    return {analysis, std::move(built), view, derived};
}

// Each gallery is built once and shared by the tests that look at it.
const GalleryRun& runGallery(const std::shared_ptr<const Volume>& v, BoundaryColours colours = BoundaryColours::Random) {
    static std::map<std::pair<const Volume*, int>, GalleryRun> runs;
    const auto key = std::pair(v.get(), int(colours));
    auto it = runs.find(key);
    if (it == runs.end()) it = runs.emplace(key, buildRun(v, colours)).first;
    return it->second;
}

// The interior of the head: voxels more than `depthMm` inside its outer surface (the head: every
// voxel not reached from the grid's faces through voxels below `threshold`, so cavities count as
// inside), as a 0/1 field. Eroded one voxel step at a time along each axis while the depth walked
// along it stays within `depthMm`: on ch2 (1 mm) the scalp and the skull are about 10 mm, so what
// lies deeper is the brain; on the CT phantom, what the skull encloses.
std::shared_ptr<DerivedField> interiorMask(const Volume& v, double threshold, double depthMm) {
    const auto& d = v.dimensions();
    const std::size_t n = v.voxelCount();
    std::vector<std::uint8_t> outside(n, 0);
    std::vector<std::size_t> queue;
    auto push = [&](int x, int y, int z) {
        if (x < 0 || y < 0 || z < 0 || x >= d[0] || y >= d[1] || z >= d[2]) return;
        const std::size_t i = v.index(x, y, z);
        if (outside[i] || v.primary().value(i) >= threshold) return;
        outside[i] = 1;
        queue.push_back(i);
    };
    for (int z = 0; z < d[2]; ++z)
        for (int y = 0; y < d[1]; ++y)
            for (int x = 0; x < d[0]; ++x)
                if (x == 0 || y == 0 || z == 0 || x == d[0] - 1 || y == d[1] - 1 || z == d[2] - 1) push(x, y, z);
    while (!queue.empty()) {
        const std::size_t i = queue.back();
        queue.pop_back();
        const int x = int(i % std::size_t(d[0])), y = int(i / std::size_t(d[0]) % std::size_t(d[1])),
                  z = int(i / (std::size_t(d[0]) * std::size_t(d[1])));
        push(x - 1, y, z), push(x + 1, y, z), push(x, y - 1, z), push(x, y + 1, z), push(x, y, z - 1), push(x, y, z + 1);
    }
    std::vector<std::uint8_t> inside(n);
    for (std::size_t i = 0; i < n; ++i) inside[i] = !outside[i];
    for (int axis = 0; axis < 3; ++axis) {
        const int steps = int(depthMm / v.spacing()[std::size_t(axis)]);
        for (int s = 0; s < steps; ++s) {
            std::vector<std::uint8_t> next = inside;
            for (int z = 0; z < d[2]; ++z)
                for (int y = 0; y < d[1]; ++y)
                    for (int x = 0; x < d[0]; ++x) {
                        const std::size_t i = v.index(x, y, z);
                        if (!inside[i]) continue;
                        int c[3] = {x, y, z};
                        for (int delta : {-1, 1}) {
                            int e[3] = {c[0], c[1], c[2]};
                            e[axis] += delta;
                            if (e[axis] < 0 || e[axis] >= d[std::size_t(axis)] || !inside[v.index(e[0], e[1], e[2])]) next[i] = 0;
                        }
                    }
            inside.swap(next);
        }
    }
    auto field = std::make_shared<DerivedField>(d, 1, DerivedField::Storage::UInt16);
    field->setRange(0, {0.0, 1.0});
    for (std::size_t i = 0; i < n; ++i) field->words()[i] = inside[i] ? 65535 : 0;
    return field;
}

// The share of what a design shows that comes from the interior: its visibility over a 2D table
// whose second axis is the mask (both rows the TF), unshaded, at a fine step. A buried design's
// ramp over occlusion (GalleryDesign.h) rides on the same axis: y = mask / 2 + 0.499 * ramp, the
// table's rows in each half the TF times the ramp at their centre (where the mask's edge blends
// two voxels, a sample mixes the halves: a thin shell 10 mm deep, not what is measured).
double interiorShare(const Volume& v, const genetic::Design& design, const std::shared_ptr<const DerivedField>& mask, const DerivedData& derived,
                     const ViewState& view) {
    const auto one = design.tf.classification({v, nullptr});
    const Table1D& t1 = *one.as<Table1D>();
    Table2D t;
    t.width = int(t1.table.size());
    t.x = t1.axis;
    t.y.range = {0.0, 1.0};
    if (!design.buried()) {
        t.height = 2;
        t.y.derived = mask;
        t.table = t1.table;
        t.table.insert(t.table.end(), t1.table.begin(), t1.table.end());
    } else {
        const auto occlusion = derived.find<DerivedField>(derived::occlusionKey(design.tf.field(), genetic::kBuriedRadius));
        if (!occlusion) return 0.0;
        const float from = design.buriedFrom, to = std::min(1.f, from * genetic::kBuriedRamp);
        auto ramp = [&](double o) { return std::clamp((o - from) / std::max(1e-6f, to - from), 0.0, 1.0); };
        auto y = std::make_shared<DerivedField>(v.dimensions(), 1, DerivedField::Storage::UInt16);
        y->setRange(0, {0.0, 1.0});
        for (std::size_t i = 0; i < v.voxelCount(); ++i)
            y->words()[i] = std::uint16_t(std::lround(65535.0 * (0.5 * (mask->value(i) > 0.5f) + 0.499 * ramp(occlusion->value(i)))));
        constexpr int kRows = 64;
        t.height = 2 * kRows;
        t.y.derived = y;
        for (int j = 0; j < t.height; ++j) {
            const double centre = (j + 0.5) / t.height, g = std::clamp((centre - 0.5 * (j >= kRows)) / 0.499, 0.0, 1.0);
            for (Rgba e : t1.table) {
                e.a = float(e.a * g);
                t.table.push_back(e);
            }
        }
    }
    RenderOptions o;
    o.size = QSize(96, 96);
    o.stepVoxels = 0.5f;
    const VisibilityHistogram h = measureVisibility(v, Classification(t), view, o);
    return h.shareOf(h.x, {0.5, 1.0});
}

}  // namespace

class TestDesignersReal : public QObject {
    Q_OBJECT
    std::shared_ptr<Volume> m_ch2, m_ct;

private slots:
    void initTestCase() {
        tf2d::registerKind();
        TFD_REQUIRE_FILE(test::ch2Path(), "Debian's mricron-data");
        TFD_REQUIRE_FILE(test::philipsCtFolder(), "tests/data/real in the clone");
        m_ch2 = open(test::ch2Path());
        m_ct = open(test::philipsCtFolder());
        QVERIFY(m_ch2 && m_ct);
    }

    void ctBoundariesMeanSomething() {
        const auto base = TransferFunction1D::defaultFor(m_ct->primary(), m_ct->modality);
        const auto a = BoundaryAnalysis::compute(*m_ct, base.range());
        QVERIFY2(!a.boundaries.empty() && a.boundaries.size() <= 8, qPrintable(QString::number(a.boundaries.size())));
        // Air (-1000 HU) to soft tissue (about 0 to 100): the surface of everything, centred
        // about half-way (-500 HU, within 100).
        const bool airSoft = std::any_of(a.boundaries.begin(), a.boundaries.end(), [](const Boundary& b) {
            return b.below < -900 && b.above > -100 && b.above < 200 && b.centre > -600 && b.centre < -400;
        });
        // Soft tissue to bone: centred between 150 and 500 HU, from a material at soft tissue or
        // above to one at bone density (300 HU or more).
        const bool softBone = std::any_of(a.boundaries.begin(), a.boundaries.end(),
                                          [](const Boundary& b) { return b.centre >= 150 && b.centre <= 500 && b.below > -100 && b.above >= 300; });
        QString found;
        for (const auto& b : a.boundaries)
            found += QStringLiteral(" %1 [%2, %3] %4/%5;").arg(b.centre).arg(b.lower).arg(b.upper).arg(b.below).arg(b.above);
        QVERIFY2(airSoft, qPrintable(found));
        QVERIFY2(softBone, qPrintable(found));
    }

    void ctSigmaAgreesWithALineProfile() {
        const double profile = skullProfileSigma(*m_ct);
        QVERIFY2(profile > 0.3 && profile < 1.2, qPrintable(QString::number(profile)));
        const auto a = BoundaryAnalysis::compute(*m_ct, TransferFunction1D::defaultFor(m_ct->primary(), m_ct->modality).range());
        // The analysis averages the blur over every surface's orientation; in-plane the profile
        // measures it, through-plane the 5 mm slices add their box blur (sigma = 5 / sqrt(12)).
        // So: between the in-plane profile (less 10 %) and both together (plus 10 %).
        const double dz = m_ct->spacing()[2];
        const double lo = 0.9 * profile, hi = 1.1 * std::sqrt(profile * profile + dz * dz / 12.0);
        qInfo("sigma %.3f mm from the analysis; line profile across the skull %.3f mm; band [%.3f, %.3f] mm", a.sigmaMm(), profile, lo, hi);
        QVERIFY(a.sigmaMm() >= lo && a.sigmaMm() <= hi);
    }

    void ch2BoundariesIncludeScalpAndGreyWhite() {
        const auto base = TransferFunction1D::defaultFor(m_ch2->primary(), m_ch2->modality);
        const auto a = BoundaryAnalysis::compute(*m_ch2, base.range());
        QVERIFY2(a.sigma > 0.3, qPrintable(QString::number(a.sigma)));  // was 0 before: defined now
        const auto [grey, white] = greyAndWhite(*m_ch2);
        QVERIFY2(grey > 70 && white > grey + 15, qPrintable(QStringLiteral("%1 %2").arg(grey).arg(white)));
        QString found;
        for (const auto& b : a.boundaries)
            found += QStringLiteral(" %1 [%2, %3] %4/%5;").arg(b.centre).arg(b.lower).arg(b.upper).arg(b.below).arg(b.above);
        // Grey/white: between the two histogram modes, within 6 values.
        const bool greyWhite = std::any_of(a.boundaries.begin(), a.boundaries.end(), [&, grey = grey, white = white](const Boundary& b) {
            return std::abs(b.below - grey) <= 6 && std::abs(b.above - white) <= 6;
        });
        QVERIFY2(greyWhite, qPrintable(found));
        // Background/scalp: a boundary below grey matter that, emphasised alone, shows the head's
        // outer surface: its silhouette is the head's (everything above the background).
        ViewState view;
        view.camera = Camera::home(m_ch2->direction());
        RenderOptions o = thumbnailOptions(*m_ch2, QSize(96, 96));
        TransferFunction1D everything(base.range(), 256);
        everything.setPoints({{9.5, {1, 1, 1, 0}}, {10.5, {1, 1, 1, 1}}, {254, {1, 1, 1, 1}}});
        const QRgb bg = o.background.rgb();
        const QImage head = visibleMask(renderVolume(*m_ch2, everything, view, o), bg);
        bool scalp = false;
        TfGenerationParameters strong;
        strong.minOpacity = strong.maxOpacity = 0.9f;
        for (int i = 0; i < int(a.boundaries.size()); ++i) {
            if (a.boundaries[std::size_t(i)].upper >= grey) continue;
            std::mt19937_64 rng(1);
            const double overlap = iou(head, visibleMask(renderVolume(*m_ch2, boundaryTf(a, {i}, strong, rng), view, o), bg));
            qInfo("boundary %d (%.0f, below grey matter): silhouette IoU with the head %.3f", i + 1, a.boundaries[std::size_t(i)].centre, overlap);
            scalp = scalp || overlap >= 0.9;
        }
        QVERIFY2(scalp, qPrintable(found));
    }

    void ch2SigmaAndPAreStable() {
        const ValueRange range = TransferFunction1D::defaultFor(m_ch2->primary(), m_ch2->modality).range();
        BoundaryParameters p;
        std::vector<double> sigmas;
        for (int bins : {128, 256}) {
            p.valueBins = bins;
            const auto a = BoundaryAnalysis::compute(*m_ch2, range, p);
            int used = 0, defined = 0;
            for (std::size_t i = 0; i < a.counts.size(); ++i)
                if (a.counts[i] > 0 && a.binCentres[i] > 5) {
                    ++used;
                    defined += std::isfinite(a.p[i]);
                }
            QVERIFY2(defined >= 0.9 * used, qPrintable(QStringLiteral("%1 of %2").arg(defined).arg(used)));
            sigmas.push_back(a.sigma);
        }
        QVERIFY2(std::abs(sigmas[0] - sigmas[1]) <= 0.15 * sigmas[1], qPrintable(QStringLiteral("%1 %2").arg(sigmas[0]).arg(sigmas[1])));
    }

    void galleryShowsDifferentLooks_data() {
        QTest::addColumn<QString>("volume");
        QTest::addColumn<int>("palette");
        QTest::addColumn<int>("minimum");
        // ch2: twelve looks, as the issue asks. The CT phantom (a skull with air inside, a head-rest
        // and a few inserts) has fewer that a 1D TF can tell apart: a random search over 600
        // one-to-three-triangle TFs found eleven by the same rule, three of them fog of air noise.
        QTest::newRow("ch2, random colours") << QStringLiteral("ch2") << int(BoundaryColours::Random) << 12;
        QTest::newRow("ch2, tissue colours") << QStringLiteral("ch2") << int(BoundaryColours::Tissue) << 10;
        QTest::newRow("CT, random colours") << QStringLiteral("ct") << int(BoundaryColours::Random) << 7;
        QTest::newRow("CT, tissue colours") << QStringLiteral("ct") << int(BoundaryColours::Tissue) << 7;
    }

    // The rule: each tile's luminance over 21 x 21 blocks, normalised; the same look when these
    // correlate at 0.8 or more over the blocks either shows (genetic::lookCorrelation). Distinct
    // looks are counted greedily in tile order.
    void galleryShowsDifferentLooks() {
        QFETCH(QString, volume);
        QFETCH(int, palette);
        QFETCH(int, minimum);
        const auto& v = volume == QLatin1String("ch2") ? m_ch2 : m_ct;
        const GalleryRun& run = runGallery(v, BoundaryColours(palette));
        const auto& g = run.assembly;
        const QRgb bg = RenderOptions{}.background.rgb();
        std::vector<genetic::LookSignature> looks, structure;
        for (int t = 0; t < int(g.tiles().size()); ++t) {
            looks.push_back(genetic::LookSignature::of(g.thumbnails()[std::size_t(t)], bg));
            // Structure alone: the same TF in one grey, so colour cannot make a look.
            structure.push_back(genetic::LookSignature::of(
                renderVolume(*v, *g.design(t).structure(), run.view, thumbnailOptions(*v, QSize(128, 128)), nullptr, run.derived.get()), bg));
        }
        const int distinct = genetic::distinctLooks(looks), structural = genetic::distinctLooks(structure);
        qInfo("%s: %d tiles, %d distinct looks (%d in grey), %d boundaries", qPrintable(volume), int(g.tiles().size()), distinct, structural,
              int(run.analysis->boundaries.size()));
        QVERIFY2(distinct >= minimum, qPrintable(QString::number(distinct)));
        QVERIFY2(structural >= minimum - 1, qPrintable(QString::number(structural)));
        // Every boundary alone at least once; no tile mostly speckle or nearly empty unless it is
        // that boundary's only view.
        for (int b = 0; b < int(run.analysis->boundaries.size()); ++b) {
            int alone = 0;
            for (int t = 0; t < int(g.tiles().size()); ++t) alone += g.design(t).singleBoundary() == b;
            QVERIFY2(alone >= 1, qPrintable(QStringLiteral("boundary %1 is never shown alone").arg(b + 1)));
        }
        for (int t = 0; t < int(g.tiles().size()); ++t) {
            const auto& l = looks[std::size_t(t)];
            if (!l.speckled() && !l.nearlyEmpty()) continue;
            QVERIFY2(g.design(t).singleBoundary() >= 0,
                     qPrintable(QStringLiteral("tile %1: visible %2, speckle %3").arg(t).arg(l.visibleFraction).arg(l.speckleFraction)));
        }
    }

    // Issue 26: the gallery shows what it reveals. Its tiles make at least 3 different ranges most
    // visible, and at least one shows mostly the interior: on ch2 the brain under the scalp and
    // the skull, on the CT what the skull encloses (measured with an interior mask, not guessed
    // from values: scalp and brain share values on ch2).
    void galleryTilesRevealDifferentTargetsAndTheInterior_data() {
        QTest::addColumn<QString>("volume");
        QTest::addColumn<double>("threshold");  // below it: air around the head
        QTest::addColumn<double>("depth");      // mm under the head's surface that is interior
        QTest::addColumn<double>("minimum");    // of the best tile's visibility from the interior
        // ch2: the brain lies under about 10 mm of scalp and skull. A 1D TF cannot make the scalp
        // transparent and keep the white matter: of ch2's voxels from 96 to 127 (white matter),
        // 234 000 of 991 000 are outside the brain (ch2bet), so the best a 1D TF's view can be is
        // part brain; measured: 41 % for the best 1D tile of this gallery. A buried design (value
        // x occlusion at radius 12) leaves the scalp out: measured 76 % (white matter, inside).
        QTest::newRow("ch2") << QStringLiteral("ch2") << 20.0 << 10.0 << 0.6;
        // The CT phantom: a skull with air inside; its inner table lies about 4 mm in. Measured: 28 %
        // (a tile of bone, 408 to 443 HU, the outer table faint enough to show what lies under it).
        QTest::newRow("CT") << QStringLiteral("ct") << -500.0 << 4.0 << 0.2;
    }

    void galleryTilesRevealDifferentTargetsAndTheInterior() {
        QFETCH(QString, volume);
        QFETCH(double, threshold);
        QFETCH(double, depth);
        QFETCH(double, minimum);
        const auto& v = volume == QLatin1String("ch2") ? m_ch2 : m_ct;
        const GalleryRun& run = runGallery(v);
        const auto& g = run.assembly;
        const auto mask = interiorMask(*v, threshold, depth);
        std::vector<const genetic::Revealed*> targets;
        double bestInterior = 0.0;
        int bestTile = -1;
        for (int t = 0; t < int(g.tiles().size()); ++t) {
            const genetic::Revealed* r = g.revealed(t);
            QVERIFY2(r && r->most(), qPrintable(QStringLiteral("tile %1 has no visibility").arg(t + 1)));
            if (std::none_of(targets.begin(), targets.end(), [&](const genetic::Revealed* o) { return genetic::sameTarget(o, r); }))
                targets.push_back(r);
            const double interior = interiorShare(*v, g.design(t), mask, *run.derived, run.view);
            qInfo("  tile %d (%s): %.0f %% interior", t + 1, qPrintable(g.design(t).label()), 100.0 * interior);
            if (interior > bestInterior) bestInterior = interior, bestTile = t;
        }
        qInfo("%s: %d tiles, %d distinct most visible targets; tile %d (%s) shows %.0f %% interior (most visible %.0f to %.0f)", qPrintable(volume),
              int(g.tiles().size()), int(targets.size()), bestTile + 1, qPrintable(g.design(bestTile).label()), 100.0 * bestInterior,
              g.revealed(bestTile)->most()->range.min, g.revealed(bestTile)->most()->range.max);
        QVERIFY(targets.size() >= 3);
        QVERIFY2(bestInterior >= minimum, qPrintable(QString::number(bestInterior)));
        g.thumbnails()[std::size_t(bestTile)].save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/gallery-%1-most-interior.png").arg(volume));
        if (g.design(bestTile).buried()) {
            // What the tile opens: the tf2d plugin's kind, over value x occlusion at the radius.
            const QJsonObject json = g.design(bestTile).drawn()->toJson();
            QCOMPARE(json.value("kind").toString(), QStringLiteral("tf2d"));
            QCOMPARE(json.value("attributes").toArray().at(1).toString(), QStringLiteral("occlusion:%1").arg(genetic::kBuriedRadius));
            QVERIFY(run.derived->find<DerivedField>(derived::occlusionKey(0, genetic::kBuriedRadius)));
        }
    }

    // The occlusion at a wide radius over the coarsened grid (Occlusion.h, what buried designs
    // read) against the full computation, on a block of ch2 with scalp, skull and brain in it.
    void coarseOcclusionAgreesWithTheFullComputation() {
        const std::shared_ptr<const Volume> block = cropVolume(*m_ch2, {45, 134, 55, 162, 90, 180});
        derived::OcclusionParameters p;
        p.radius = 12;
        const auto full = derived::computeOcclusion(*block, p);
        DerivedData store;
        store.reset(block);
        const auto coarse = derived::occlusionAtRadius(&store, block, 0, 12);
        QCOMPARE(store.find<DerivedField>(derived::occlusionKey(0, 12)), coarse);
        QVERIFY(coarse->meta.value("coarse").toBool() && coarse->persistent);
        QVERIFY(!store.find<DerivedField>(derived::occlusionKey(0)));  // the Visibility designer's stays as it was
        double worst = 0.0, sum = 0.0;
        for (std::size_t i = 0; i < block->voxelCount(); ++i) {
            const double e = std::abs(double(coarse->value(i)) - double(full->value(i)));
            worst = std::max(worst, e);
            sum += e;
        }
        const double mean = sum / double(block->voxelCount());
        qInfo("radius 12 over the coarse grid against the full computation: worst %.4f, mean %.5f (occlusion in [0, 1])", worst, mean);
        // Measured: worst 0.019, mean 0.0025 (a buried design's ramp is 0.03 wide on ch2).
        QVERIFY(worst <= 0.025);
        QVERIFY(mean <= 0.004);
        // Below kCoarseOcclusionRadius: the full computation itself.
        p.radius = 4;
        const std::shared_ptr<const DerivedField> exact = derived::computeOcclusion(*block, p),
                                                  four = derived::occlusionAtRadius(nullptr, block, 0, 4);
        QVERIFY(std::equal(exact->words(), exact->words() + block->voxelCount(), four->words()));
    }

    // Shaded and pre-integrated: within 28 dB of the same TF at a quarter of the sample distance.
    // (30 dB until the gallery grouped by what tiles make visible too: it now also shows a
    // material's faint view of the CT's noise, 28.4 dB, measured, which the look alone folded.)
    void ctThumbnailsAreClean() {
        const GalleryRun& run = runGallery(m_ct);
        double worst = 99;
        for (int t = 0; t < int(run.assembly.tiles().size()); ++t) {
            RenderOptions fine = thumbnailOptions(*m_ct, QSize(128, 128));
            fine.stepVoxels *= 0.25f;
            const double p = psnr(run.assembly.thumbnails()[std::size_t(t)],
                                  renderVolume(*m_ct, *run.assembly.design(t).drawn(), run.view, fine, nullptr, run.derived.get()));
            worst = std::min(worst, p);
            QVERIFY2(p >= 28.0, qPrintable(QStringLiteral("tile %1 (%2): %3 dB").arg(t).arg(run.assembly.design(t).label()).arg(p)));
        }
        qInfo("worst of %d thumbnails: %.1f dB against a quarter of the sample distance", int(run.assembly.tiles().size()), worst);
    }
};

QTEST_GUILESS_MAIN(TestDesignersReal)
#include "test_designers_real.moc"
