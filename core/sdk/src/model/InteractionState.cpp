#include "tfd/InteractionState.h"

#include "tfd/Document.h"

#include <algorithm>

namespace tfd {

InteractionState::InteractionState(Document& document, QObject* parent) : QObject(parent), m_doc(document) {
    connect(&m_doc, &Document::volumeChanged, this, [this] {
        setProbe(std::nullopt);
        setPreviewTransferFunction(nullptr);
    });
    connect(&m_doc, &Document::edited, this, &InteractionState::onEdit);
}

InteractionState::~InteractionState() = default;

void InteractionState::setProbe(std::optional<ProbeSample> probe) {
    const bool same = probe.has_value() == m_probe.has_value() && (!probe || (probe->voxel == m_probe->voxel && probe->value == m_probe->value));
    if (same) return;
    m_probe = probe;
    emit probeChanged();
}

void InteractionState::clickProbe(const ProbeSample& sample) { emit probeClicked(sample); }

void InteractionState::setPreviewTransferFunction(std::shared_ptr<const TransferFunction> tf) {
    if (!tf && !m_preview) return;
    m_preview = std::move(tf);
    emit previewChanged();
}

std::shared_ptr<const TransferFunction> InteractionState::displayedTransferFunction() const {
    return m_preview ? m_preview : m_doc.transferFunctionShared();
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
