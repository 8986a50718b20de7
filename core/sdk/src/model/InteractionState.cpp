#include "tfd/InteractionState.h"

#include "tfd/Document.h"

#include <algorithm>

namespace tfd {

InteractionState::InteractionState(Document& document, QObject* parent) : QObject(parent), m_doc(document) {
    // Connected first, so the cached classification is gone before any view or the host hears
    // of the change.
    connect(&m_doc, &Document::volumeChanged, this, [this] {
        forgetClassification();
        setProbe(std::nullopt);
        setPreviewTransferFunction(nullptr);
        setViewVisibility(nullptr);
        setRayVisibility(nullptr);
        setSelectedRange(std::nullopt);
        setBrush(std::nullopt);
        if (!m_labelOverlays.empty()) {
            m_labelOverlays.clear();
            emit labelOverlayChanged();
        }
    });
    connect(&m_doc, &Document::transferFunctionChanged, this, &InteractionState::forgetClassification);
    connect(&m_doc, &Document::derivedDataChanged, this, &InteractionState::forgetClassification);
    connect(&m_doc, &Document::edited, this, &InteractionState::onEdit);
}

InteractionState::~InteractionState() = default;

void InteractionState::setProbe(std::optional<ProbeSample> probe) {
    const bool same = probe.has_value() == m_probe.has_value() && (!probe || (probe->voxel == m_probe->voxel && probe->value == m_probe->value));
    if (same) return;
    m_probe = probe;
    emit probeChanged();
}

void InteractionState::setViewVisibility(std::shared_ptr<const VisibilityHistogram> histogram) {
    if (!histogram && !m_viewVisibility) return;
    m_viewVisibility = std::move(histogram);
    emit viewVisibilityChanged();
}

void InteractionState::setRayVisibility(std::shared_ptr<const VisibilityHistogram> ray) {
    if (!ray && !m_rayVisibility) return;
    m_rayVisibility = std::move(ray);
    emit rayVisibilityChanged();
}

void InteractionState::setSelectedRange(std::optional<ValueRange> range) {
    if (range == m_selectedRange) return;
    m_selectedRange = range;
    emit selectedRangeChanged();
}

void InteractionState::setBrush(std::optional<PaintBrush> brush) {
    if (!brush && !m_brush) return;
    m_brush = brush;
    emit brushChanged();
}

void InteractionState::setLabelOverlay(const QString& owner, std::shared_ptr<const LabelOverlay> overlay) {
    auto it = std::find_if(m_labelOverlays.begin(), m_labelOverlays.end(), [&](const auto& layer) { return layer.first == owner; });
    if (it == m_labelOverlays.end()) {
        if (!overlay) return;
        m_labelOverlays.emplace_back(owner, std::move(overlay));
    } else if (overlay) {
        it->second = std::move(overlay);
    } else {
        m_labelOverlays.erase(it);
    }
    emit labelOverlayChanged();
}

std::shared_ptr<const LabelOverlay> InteractionState::labelOverlay(const QString& owner) const {
    for (const auto& [name, layer] : m_labelOverlays)
        if (name == owner) return layer;
    return nullptr;
}

std::vector<std::shared_ptr<const LabelOverlay>> InteractionState::labelOverlays() const {
    std::vector<std::shared_ptr<const LabelOverlay>> out;
    for (const auto& layer : m_labelOverlays) out.push_back(layer.second);
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a->layer < b->layer; });
    return out;
}

void InteractionState::clickProbe(const ProbeSample& sample) { emit probeClicked(sample); }

void InteractionState::setPreviewTransferFunction(std::shared_ptr<const TransferFunction> tf) {
    if (!tf && !m_preview) return;
    m_preview = std::move(tf);
    forgetClassification();
    emit previewChanged();
}

std::shared_ptr<const TransferFunction> InteractionState::displayedTransferFunction() const {
    return m_preview ? m_preview : m_doc.transferFunctionShared();
}

std::shared_ptr<const ValidatedClassification> InteractionState::displayedClassification() const {
    const auto volume = m_doc.volume();
    const auto tf = displayedTransferFunction();
    if (!volume || !tf) return nullptr;
    if (!m_classified || m_classifiedTf != tf.get() || m_classifiedVolume != volume.get()) {
        m_classified = std::make_shared<const ValidatedClassification>(ValidatedClassification::of(m_doc.classify(*tf), *volume));
        m_classifiedTf = tf.get();
        m_classifiedVolume = volume.get();
    }
    return m_classified;
}

void InteractionState::setSliceColouring(SliceColouring colouring, float opacity) {
    m_sliceColouring = std::move(colouring);
    m_sliceColouringOpacity = std::clamp(opacity, 0.f, 1.f);
    emit sliceColouringChanged();
}

void InteractionState::onEdit(EditPhase phase) {
    const bool interacting = phase == EditPhase::Dragging;
    if (interacting == m_interacting) return;
    m_interacting = interacting;
    emit interactionChanged(interacting);
}

}  // namespace tfd
