#include "BoundaryPanel.h"

#include "tfd/Document.h"
#include "tfd/JobRunner.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace tfd::plugins {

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
    const QRectF top(4, 4, width() - 8, height() * 0.58 - 6), bottom(4, height() * 0.58 + 2, width() - 8, height() * 0.42 - 6);
    // The v-g histogram (arches) with g(v) over it.
    p.drawImage(top, m_vg);
    const int n = int(a.binCentres.size());
    auto xAt = [&](const QRectF& r, int i) { return r.left() + (i + 0.5) / n * r.width(); };
    QPainterPath gPath;
    for (int i = 0; i < n; ++i) {
        const QPointF pt(xAt(top, i), top.bottom() - std::min(1.0, a.g[std::size_t(i)] / std::max(1e-9, a.gHistMax)) * top.height());
        i == 0 ? gPath.moveTo(pt) : gPath.lineTo(pt);
    }
    p.setPen(QPen(QColor(255, 200, 60), 1.5));
    p.drawPath(gPath);
    p.setPen(QColor(220, 220, 230));
    p.drawText(top.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignTop, tr("v-g histogram, g(v)"));
    // p(v), clipped to +-4 sigma, with the boundary values.
    p.fillRect(bottom, QColor(28, 30, 36));
    const double lim = 4.0 * std::max(0.5, a.sigmaMeasured);
    const double zero = bottom.center().y();
    p.setPen(QColor(90, 90, 100));
    p.drawLine(QPointF(bottom.left(), zero), QPointF(bottom.right(), zero));
    QPainterPath pPath;
    bool drawing = false;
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
    p.setPen(QPen(QColor(255, 80, 80), 1));
    for (int b : a.boundaryBins) p.drawLine(QPointF(xAt(bottom, b), bottom.top()), QPointF(xAt(bottom, b), bottom.bottom()));
    p.setPen(QColor(220, 220, 230));
    p.drawText(bottom.adjusted(4, 2, -4, -2), Qt::AlignLeft | Qt::AlignTop,
               tr("p(v) (voxels), boundary values in red; sigma = %1").arg(a.sigma, 0, 'f', 2));
}

BoundaryPanel::BoundaryPanel(PluginContext& context, QWidget* parent)
    : QWidget(parent), m_context(context), m_plots(new BoundaryPlots(this)), m_kernel(new QDoubleSpinBox(this)),
      m_gradientThreshold(new QDoubleSpinBox(this)), m_positionThreshold(new QDoubleSpinBox(this)), m_minOpacity(new QDoubleSpinBox(this)),
      m_maxOpacity(new QDoubleSpinBox(this)), m_width(new QDoubleSpinBox(this)), m_maxPoints(new QSpinBox(this)), m_seed(new QSpinBox(this)),
      m_generate(new QPushButton(tr("Generate TF"), this)), m_status(new QLabel(this)) {
    setObjectName(QStringLiteral("boundaryPanel"));
    auto* layout = new QHBoxLayout(this);
    auto* form = new QFormLayout;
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
    spin(m_width, 0.5, 50.0, gp.triangleWidth * 100, 0.5, 1, tr(" % of range"));
    m_maxPoints->setRange(1, 16);
    m_maxPoints->setValue(gp.maxPoints);
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(1998);
    form->addRow(tr("Derivative scale"), m_kernel);
    form->addRow(tr("Gradient threshold"), m_gradientThreshold);
    form->addRow(tr("|p(v)| below"), m_positionThreshold);
    form->addRow(tr("Opacity from"), m_minOpacity);
    form->addRow(tr("Opacity to"), m_maxOpacity);
    form->addRow(tr("Triangle width"), m_width);
    form->addRow(tr("Control points up to"), m_maxPoints);
    form->addRow(tr("Seed"), m_seed);
    auto* analyseButton = new QPushButton(tr("Analyse"), this);
    analyseButton->setObjectName(QStringLiteral("analyseButton"));
    m_generate->setObjectName(QStringLiteral("generateButton"));
    m_generate->setEnabled(false);
    form->addRow(analyseButton, m_generate);
    m_status->setWordWrap(true);
    form->addRow(m_status);
    layout->addLayout(form);
    layout->addWidget(m_plots, 1);
    connect(analyseButton, &QPushButton::clicked, this, &BoundaryPanel::analyse);
    connect(m_generate, &QPushButton::clicked, this, &BoundaryPanel::generate);
    connect(m_seed, &QSpinBox::valueChanged, this, [this](int s) { m_rng.seed(quint64(s)); });
    m_rng.seed(quint64(m_seed->value()));
    // New thresholds re-select boundary values at once: no new derivatives are needed.
    for (QDoubleSpinBox* s : {m_gradientThreshold, m_positionThreshold})
        connect(s, &QDoubleSpinBox::valueChanged, this, [this] {
            if (!m_analysis) return;
            auto copy = std::make_shared<BoundaryAnalysis>(*m_analysis);
            copy->selectBoundaries(parameters());
            m_analysis = copy;
            m_plots->setAnalysis(m_analysis);
        });
    connect(&m_context.document(), &Document::volumeChanged, this, [this] {
        m_analysis.reset();
        m_plots->setAnalysis(nullptr);
        m_generate->setEnabled(false);
    });
}

BoundaryParameters BoundaryPanel::parameters() const {
    BoundaryParameters p;
    p.kernelScale = m_kernel->value();
    p.gradientThreshold = m_gradientThreshold->value() / 100.0;
    p.positionThreshold = m_positionThreshold->value();
    if (const auto* tf = m_context.document().transferFunction1D()) p.valueBins = std::min(tf->tableSize(), 512);
    return p;
}

void BoundaryPanel::analyse() {
    Document& doc = m_context.document();
    const auto volume = doc.volume();
    if (!volume || m_busy) return;
    const ValueRange range = doc.transferFunction1D() ? doc.transferFunction1D()->range() : volume->primary().range();
    const BoundaryParameters params = parameters();
    auto result = std::make_shared<std::shared_ptr<const BoundaryAnalysis>>();
    m_busy = true;
    m_status->setText(tr("Computing derivatives and the histogram volume..."));
    m_context.jobs().submit(
        tr("Boundary analysis"), [volume, range, params, result](JobControl& c) { *result = BoundaryAnalysis::cached(volume, range, params, &c); },
        [self = QPointer<BoundaryPanel>(this), result](const JobOutcome& outcome) {
            if (!self) return;
            self->m_busy = false;
            if (outcome.status != JobOutcome::Status::Finished) {
                self->m_status->setText(outcome.status == JobOutcome::Status::Cancelled ? tr("Cancelled.") : outcome.error);
                return;
            }
            self->m_analysis = *result;
            self->m_plots->setAnalysis(self->m_analysis);
            self->m_generate->setEnabled(true);
            self->m_status->setText(tr("sigma %1 voxels, %n boundary value(s).", nullptr, int(self->m_analysis->boundaryValues.size()))
                                        .arg(self->m_analysis->sigma, 0, 'f', 2));
            emit self->analysed();
        });
}

void BoundaryPanel::generate() {
    if (!m_analysis) return;
    TfGenerationParameters gp;
    gp.minOpacity = float(std::min(m_minOpacity->value(), m_maxOpacity->value()));
    gp.maxOpacity = float(std::max(m_minOpacity->value(), m_maxOpacity->value()));
    gp.triangleWidth = m_width->value() / 100.0;
    gp.maxPoints = m_maxPoints->value();
    if (const auto* tf = m_context.document().transferFunction1D()) gp.tableSize = tf->tableSize();
    m_context.document().editTransferFunction(std::make_unique<TransferFunction1D>(generateBoundaryTf(*m_analysis, gp, m_rng)),
                                              tr("Generate TF from boundaries"));
}

}  // namespace tfd::plugins
