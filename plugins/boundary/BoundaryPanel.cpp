#include "BoundaryPanel.h"
#include "tfd/ColourMaps.h"

#include "tfd/Document.h"
#include "tfd/JobRunner.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonObject>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace tfd::boundary {

BoundaryPlots::BoundaryPlots(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("boundaryPlots"));
    setMinimumSize(260, 180);
}

void BoundaryPlots::setAnalysis(std::shared_ptr<const BoundaryAnalysis> analysis) {
    m_analysis = std::move(analysis);
    m_vg = QImage();
    if (m_analysis && !m_analysis->vgHistogram.empty()) {
        const int nv = int(m_analysis->binCentres.size()), ng = m_analysis->gradientBins;
        m_vg = QImage(nv, ng, QImage::Format_RGB32);
        double maxLog = 0.0;
        for (auto c : m_analysis->vgHistogram) maxLog = std::max(maxLog, std::log1p(double(c)));
        for (int v = 0; v < nv; ++v)
            for (int g = 0; g < ng; ++g) {
                const double t = maxLog > 0 ? std::log1p(double(m_analysis->vgHistogram[std::size_t(v) * ng + g])) / maxLog : 0.0;
                const int k = int(255 * t);
                m_vg.setPixel(v, ng - 1 - g, qRgb(k, k, std::min(255, k + 30)));
            }
    }
    update();
}

void BoundaryPlots::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(20, 21, 25));
    if (!m_analysis) {
        p.setPen(Qt::lightGray);
        p.drawText(rect(), Qt::AlignCenter, tr("Analyse the volume to see its boundaries."));
        return;
    }
    const auto& a = *m_analysis;
    const QRectF top(4, 4, width() - 8, height() * 0.58 - 6), bottom(4, height() * 0.58 + 2, width() - 8, height() * 0.42 - 18);
    const int n = int(a.binCentres.size());
    // Data value to x, over the bins' range (both pictures share it).
    auto xOf = [&](const QRectF& r, double v) { return r.left() + (v - a.binRange.min) / std::max(1e-12, a.binRange.span()) * r.width(); };
    auto xAt = [&](const QRectF& r, int i) { return xOf(r, a.binCentres[std::size_t(i)]); };
    // The boundaries: their intervals as bands, numbered as the gallery labels them, centres as lines.
    auto bands = [&](const QRectF& r, bool numbers) {
        for (int b = 0; b < int(a.boundaries.size()); ++b) {
            const Boundary& bd = a.boundaries[std::size_t(b)];
            const QColor c = QColor::fromHsvF(float(std::fmod(0.12 + 0.27 * b, 1.0)), 0.7f, 1.f);
            QColor fill = c;
            fill.setAlpha(50);
            const double x0 = xOf(r, bd.lower), x1 = std::max(x0 + 2.0, xOf(r, bd.upper));
            p.fillRect(QRectF(x0, r.top(), x1 - x0, r.height()), fill);
            p.setPen(QPen(c, 1.5));
            p.drawLine(QPointF(xOf(r, bd.centre), r.top()), QPointF(xOf(r, bd.centre), r.bottom()));
            if (numbers) p.drawText(QRectF(x0, r.top() + 2, std::max(14.0, x1 - x0), 14), Qt::AlignHCenter | Qt::AlignTop, QString::number(b + 1));
        }
    };
    // The v-g histogram (arches) with g(v) over it.
    p.drawImage(top, m_vg);
    bands(top, true);
    QPainterPath gPath;
    bool drawing = false;
    for (int i = 0; i < n; ++i) {
        if (!std::isfinite(a.g[std::size_t(i)])) {
            drawing = false;
            continue;
        }
        const QPointF pt(xAt(top, i), top.bottom() - std::min(1.0, a.g[std::size_t(i)] / std::max(1e-9, a.gHistMax)) * top.height());
        drawing ? gPath.lineTo(pt) : gPath.moveTo(pt);
        drawing = true;
    }
    p.setPen(QPen(QColor(255, 200, 60), 1.5));
    p.drawPath(gPath);
    p.setPen(QColor(220, 220, 230));
    p.drawText(top.adjusted(4, 16, -4, -2), Qt::AlignLeft | Qt::AlignTop, tr("v-g histogram, g(v)"));
    // p(v), clipped to +-4 sigma, with the boundaries' intervals.
    p.fillRect(bottom, QColor(28, 30, 36));
    bands(bottom, false);
    const double lim = 4.0 * std::max(0.5, a.sigmaMeasured);
    const double zero = bottom.center().y();
    p.setPen(QColor(90, 90, 100));
    p.drawLine(QPointF(bottom.left(), zero), QPointF(bottom.right(), zero));
    QPainterPath pPath;
    drawing = false;
    for (int i = 0; i < n; ++i) {
        const double v = a.p[std::size_t(i)];
        if (!std::isfinite(v)) {
            drawing = false;
            continue;
        }
        const QPointF pt(xAt(bottom, i), zero - std::clamp(v / lim, -1.0, 1.0) * bottom.height() * 0.5);
        drawing ? pPath.lineTo(pt) : pPath.moveTo(pt);
        drawing = true;
    }
    p.setPen(QPen(QColor(120, 200, 255), 1.5));
    p.drawPath(pPath);
    // Materials: ticks under the plot.
    p.setPen(QPen(QColor(230, 230, 235), 1));
    for (const Material& m : a.materials) {
        const double x = xOf(bottom, m.value);
        const QPointF tip(x, bottom.bottom() + 1);
        p.drawLine(tip, QPointF(x, bottom.bottom() + (m.minor ? 4 : 7)));
    }
    p.setPen(QColor(220, 220, 230));
    p.drawText(bottom.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignTop,
               tr("p(v) with the boundaries; sigma = %1 mm (%2 voxels)").arg(a.sigmaMm(), 0, 'f', 2).arg(a.sigma, 0, 'f', 2));
    const QRectF axis(bottom.left(), bottom.bottom() + 2, bottom.width(), 14);
    p.drawText(axis, Qt::AlignLeft | Qt::AlignBottom, QString::number(a.binRange.min, 'g', 5));
    p.drawText(axis, Qt::AlignRight | Qt::AlignBottom, QString::number(a.binRange.max, 'g', 5));
    p.drawText(axis, Qt::AlignHCenter | Qt::AlignBottom, tr("value (ticks: materials)"));
}

BoundaryPanel::BoundaryPanel(PluginContext& context, QWidget* parent)
    : QWidget(parent),
      m_context(context),
      m_plots(new BoundaryPlots(this)),
      m_kernel(new QDoubleSpinBox(this)),
      m_gradientThreshold(new QDoubleSpinBox(this)),
      m_positionThreshold(new QDoubleSpinBox(this)),
      m_minOpacity(new QDoubleSpinBox(this)),
      m_maxOpacity(new QDoubleSpinBox(this)),
      m_width(new QDoubleSpinBox(this)),
      m_maxPoints(new QSpinBox(this)),
      m_seed(new QSpinBox(this)),
      m_colours(new QComboBox(this)),
      m_generate(new QPushButton(tr("Generate TF"), this)),
      m_make2d(new QPushButton(tr("Make 2D TF"), this)),
      m_status(new QLabel(this)),
      m_list(new QLabel(this)) {
    setObjectName(QStringLiteral("boundaryPanel"));
    auto* layout = new QHBoxLayout(this);
    auto* form = new QGridLayout;
    auto spin = [](QDoubleSpinBox* s, double lo, double hi, double v, double step, int decimals, const QString& suffix) {
        s->setRange(lo, hi);
        s->setValue(v);
        s->setSingleStep(step);
        s->setDecimals(decimals);
        s->setSuffix(suffix);
    };
    const BoundaryParameters bp;
    const TfGenerationParameters gp;
    spin(m_kernel, 0.0, 5.0, bp.kernelScale, 0.1, 2, tr(" vx"));
    spin(m_gradientThreshold, 0.0, 50.0, bp.gradientThreshold * 100, 1, 1, tr(" % of g max"));
    spin(m_positionThreshold, 0.1, 5.0, bp.positionThreshold, 0.1, 2, tr(" sigma"));
    spin(m_minOpacity, 0.0, 1.0, gp.minOpacity, 0.05, 2, {});
    spin(m_maxOpacity, 0.0, 1.0, gp.maxOpacity, 0.05, 2, {});
    spin(m_width, 10.0, 150.0, gp.maxWidthFactor * 100, 5, 0, tr(" % of its interval"));
    m_width->setToolTip(tr("The widest a boundary's triangle may be; each is drawn between 40 % of this and this"));
    m_colours->setObjectName(QStringLiteral("boundaryColoursCombo"));
    m_colours->addItem(tr("Random (two per boundary)"), QStringLiteral("random"));
    m_colours->addItem(tr("Tissue (CT by HU, MR grey-white)"), QStringLiteral("tissue"));
    // Colour maps: each material takes the map's colour at its value.
    for (const auto& [name, title] : palettes())
        if (m_colours->findData(name) < 0)
            m_colours->addItem(QIcon(QPixmap::fromImage(colourMapStrip(*ColourMap::byId(name), QSize(32, 12)))), title, name);
    m_maxPoints->setRange(1, 16);
    m_maxPoints->setValue(gp.maxPoints);
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(1998);
    // Two columns of settings, so the panel fits a bottom dock beside its pictures.
    auto add = [&](int row, int column, const QString& label, QWidget* field) {
        auto* l = new QLabel(label, this);
        l->setBuddy(field);
        form->addWidget(l, row, 2 * column);
        form->addWidget(field, row, 2 * column + 1);
    };
    add(0, 0, tr("Derivative scale"), m_kernel);
    add(0, 1, tr("Gradient threshold"), m_gradientThreshold);
    add(1, 0, tr("|p(v)| below"), m_positionThreshold);
    add(1, 1, tr("Colours"), m_colours);
    add(2, 0, tr("Opacity from"), m_minOpacity);
    add(2, 1, tr("Opacity to"), m_maxOpacity);
    add(3, 0, tr("Triangle width up to"), m_width);
    add(3, 1, tr("Control points up to"), m_maxPoints);
    add(4, 0, tr("Seed"), m_seed);
    auto* analyseButton = new QPushButton(tr("Analyse"), this);
    analyseButton->setObjectName(QStringLiteral("analyseButton"));
    m_generate->setObjectName(QStringLiteral("generateButton"));
    m_generate->setEnabled(false);
    form->addWidget(analyseButton, 5, 1);
    form->addWidget(m_generate, 5, 3);
    m_make2d->setObjectName(QStringLiteral("make2dButton"));
    m_make2d->setEnabled(false);
    form->addWidget(m_make2d, 5, 2);
    m_status->setWordWrap(true);
    form->addWidget(m_status, 6, 0, 1, 4);
    form->setRowStretch(7, 1);
    layout->addLayout(form);
    auto* right = new QVBoxLayout;
    right->addWidget(m_plots, 1);
    m_list->setObjectName(QStringLiteral("boundaryList"));
    m_list->setWordWrap(true);
    m_list->setTextInteractionFlags(Qt::TextSelectableByMouse);
    right->addWidget(m_list);
    layout->addLayout(right, 1);
    connect(analyseButton, &QPushButton::clicked, this, &BoundaryPanel::analyse);
    connect(m_generate, &QPushButton::clicked, this, &BoundaryPanel::generate);
    connect(m_make2d, &QPushButton::clicked, this, &BoundaryPanel::make2d);
    connect(m_seed, &QSpinBox::valueChanged, this, [this](int s) { m_rng.seed(quint64(s)); });
    m_rng.seed(quint64(m_seed->value()));
    // New thresholds re-select boundary values at once: no new derivatives are needed.
    for (QDoubleSpinBox* s : {m_gradientThreshold, m_positionThreshold})
        connect(s, &QDoubleSpinBox::valueChanged, this, [this] {
            if (!m_analysis) return;
            auto copy = std::make_shared<BoundaryAnalysis>(*m_analysis);
            copy->selectBoundaries(parameters());
            m_analysis = copy;
            showAnalysis();
        });
    connect(&m_context.document(), &Document::volumeChanged, this, [this] {
        m_analysis.reset();
        showAnalysis();
        // The gallery analyses every new volume; this panel shares that analysis (cached).
        QTimer::singleShot(0, this, &BoundaryPanel::analyse);
    });
}

QString BoundaryPanel::materialName(double value) const {
    const auto& volume = m_context.document().volume();
    if (!volume || volume->modality.compare(QLatin1String("CT"), Qt::CaseInsensitive) != 0) return QString::number(value, 'g', 4);
    // Hounsfield units name the tissue.
    const QString name = value < -900   ? tr("air")
                         : value < -400 ? tr("lung")
                         : value < -30  ? tr("fat")
                         : value < 150  ? tr("soft tissue")
                         : value < 400  ? tr("dense tissue")
                                        : tr("bone");
    return tr("%1 (%2 HU)").arg(name).arg(value, 0, 'f', 0);
}

void BoundaryPanel::showAnalysis() {
    m_plots->setAnalysis(m_analysis);
    m_generate->setEnabled(bool(m_analysis));
    const bool has2d = TransferFunction::isKindRegistered(QStringLiteral("tf2d"));
    m_make2d->setEnabled(m_analysis && has2d && !m_analysis->boundaries.empty());
    m_make2d->setToolTip(has2d ? tr("One Kniss triangle per boundary in a 2D TF over value and gradient magnitude")
                               : tr("Needs the 2D transfer function plugin, which is not loaded"));
    if (!m_analysis) {
        m_list->clear();
        return;
    }
    const auto& a = *m_analysis;
    m_status->setText(
        tr("sigma %1 mm (%2 voxels), %n boundar(ies).", nullptr, int(a.boundaries.size())).arg(a.sigmaMm(), 0, 'f', 2).arg(a.sigma, 0, 'f', 2));
    QStringList lines;
    for (int i = 0; i < int(a.boundaries.size()); ++i) {
        const Boundary& b = a.boundaries[std::size_t(i)];
        lines << tr("%1: centre %2, interval [%3, %4], between %5 and %6, strength %7")
                     .arg(i + 1)
                     .arg(b.centre, 0, 'g', 4)
                     .arg(b.lower, 0, 'g', 4)
                     .arg(b.upper, 0, 'g', 4)
                     .arg(materialName(b.below), materialName(b.above))
                     .arg(b.strength, 0, 'g', 3);
    }
    m_list->setText(lines.isEmpty() ? tr("No boundary found: the data may be constant or very noisy.") : lines.join(QLatin1Char('\n')));
}

BoundaryParameters BoundaryPanel::parameters() const {
    BoundaryParameters p;
    p.field = m_context.document().activeField();
    p.kernelScale = m_kernel->value();
    p.gradientThreshold = m_gradientThreshold->value() / 100.0;
    p.positionThreshold = m_positionThreshold->value();
    return p;
}

void BoundaryPanel::analyse() {
    Document& doc = m_context.document();
    const auto volume = doc.volume();
    if (!volume || m_busy) return;
    const BoundaryParameters params = parameters();
    // Over the active 1D TF's range when it is over the analysed field (generated TFs replace it).
    const TransferFunction1D* one = doc.transferFunction1D();
    const ValueRange range = one && one->field() == params.field ? one->range() : volume->field(params.field).range();
    auto result = std::make_shared<std::shared_ptr<const BoundaryAnalysis>>();
    m_busy = true;
    m_status->setText(tr("Computing derivatives and the histogram volume..."));
    DerivedData* store = &doc.derived();
    m_context.jobs().submit(
        tr("Boundary analysis"),
        [store, volume, range, params, result](JobControl& c) { *result = BoundaryAnalysis::obtain(store, volume, range, params, &c); },
        [self = QPointer<BoundaryPanel>(this), result](const JobOutcome& outcome) {
            if (!self) return;
            self->m_busy = false;
            if (outcome.status != JobOutcome::Status::Finished) {
                self->m_status->setText(outcome.status == JobOutcome::Status::Cancelled ? tr("Cancelled.") : outcome.error);
                return;
            }
            self->m_analysis = *result;
            self->showAnalysis();
            emit self->analysed();
        });
}

TfGenerationParameters BoundaryPanel::generationParameters() const {
    TfGenerationParameters gp;
    gp.minOpacity = float(std::min(m_minOpacity->value(), m_maxOpacity->value()));
    gp.maxOpacity = float(std::max(m_minOpacity->value(), m_maxOpacity->value()));
    gp.maxWidthFactor = m_width->value() / 100.0;
    gp.minWidthFactor = 0.4 * gp.maxWidthFactor;
    boundary::setPalette(m_colours->currentData().toString(), gp);
    if (const auto& v = m_context.document().volume()) gp.modality = v->modality;
    gp.maxPoints = m_maxPoints->value();
    if (const auto* tf = m_context.document().transferFunction1D()) gp.tableSize = tf->tableSize();
    return gp;
}

void BoundaryPanel::generate() {
    if (!m_analysis) return;
    m_context.document().editTransferFunction(std::make_unique<TransferFunction1D>(generateBoundaryTf(*m_analysis, generationParameters(), m_rng)),
                                              tr("Generate TF from boundaries"));
}

void BoundaryPanel::make2d() {
    const auto& volume = m_context.document().volume();
    if (!m_analysis || !volume) return;
    const BoundaryAnalysis& a = *m_analysis;
    // Colours and opacities as the 1D result gives them: a TF emphasising every boundary.
    TfGenerationParameters gp = generationParameters();
    std::vector<int> all(a.boundaries.size());
    for (std::size_t b = 0; b < all.size(); ++b) all[b] = int(b);
    const TransferFunction1D colours = boundaryTf(a, all, gp, m_rng);
    // Gradients per mm; a boundary of blur sigma holds |v - centre| <= sigma * g.
    const double perMm = 1.0 / a.voxelSize, sigmaMm = std::max(a.sigmaMm(), 0.5 * a.voxelSize);
    QJsonArray widgets;
    double top = 0.0;
    for (const Boundary& b : a.boundaries) {
        const double peak = b.strength * perMm;
        top = std::max(top, peak);
        Rgba c = colours.evaluate(b.centre);
        float opacity = c.a;
        for (double v = b.lower; v <= b.upper; v += std::max(1e-9, b.width() / 16)) opacity = std::max(opacity, colours.evaluate(v).a);
        const double y1 = 1.2 * peak;
        widgets.append(QJsonObject{{"shape", "triangle"},
                                   {"value", b.centre},
                                   {"halfWidth", sigmaMm * y1},
                                   {"gradient", QJsonArray{0.15 * peak, y1}},
                                   {"color", QJsonArray{c.r, c.g, c.b}},
                                   {"opacity", std::clamp(double(opacity), 0.2, 0.9)},
                                   {"falloff", 0.4}});
    }
    const QJsonObject json{{"kind", "tf2d"},
                           {"attributes", QJsonArray{"value", "gradient-magnitude"}},
                           {"kernel", parameters().kernelScale},
                           {"aspect", top > 0 ? 1.2 * top / std::max(1e-9, a.range.span()) : 1.0},
                           {"widgets", widgets}};
    QString error;
    auto tf = TransferFunction::fromJson(json, &error);
    if (!tf) {
        m_status->setText(tr("No 2D TF: %1").arg(error));
        return;
    }
    m_context.document().editTransferFunction(std::move(tf), tr("Make 2D TF from boundaries"));
    m_status->setText(tr("A 2D TF with %n triangle(s), one per boundary.", nullptr, int(a.boundaries.size())));
}

}  // namespace tfd::boundary
