#include "tfd/Document.h"

#include "tfd/Commands.h"
#include "tfd/TransferFunction1D.h"

#include <QCryptographicHash>
#include <QMetaObject>
#include <QPointer>

namespace tfd {

Document::Document(QObject* parent) : QObject(parent), m_tf(std::make_shared<TransferFunction1D>()) {
    // Derived data may be stored from job threads: tell the GUI thread.
    m_derived.setChangeCallback([this](const QString& key) {
        QMetaObject::invokeMethod(
            this, [this, key] { emit derivedDataChanged(key); }, Qt::QueuedConnection);
    });
}

Document::~Document() { m_derived.setChangeCallback({}); }

void Document::setVolume(std::shared_ptr<const Volume> volume, const QString& source) {
    m_volume = std::move(volume);
    m_source = source;
    m_undo.clear();
    m_history.clear();
    m_derived.reset(m_volume);
    m_view = ViewState{};
    if (m_volume) m_view.camera = Camera::home(m_volume->direction());
    m_sourceCrop.reset();
    m_checksum.clear();
    if (m_volume && m_volume->fieldCount() > 0)
        m_tf = std::make_shared<TransferFunction1D>(TransferFunction1D::defaultFor(m_volume->primary(), m_volume->modality));
    else
        m_tf = std::make_shared<TransferFunction1D>();
    emit volumeChanged();
    emit transferFunctionChanged();
    emit viewStateChanged();
}

const TransferFunction1D* Document::transferFunction1D() const { return dynamic_cast<const TransferFunction1D*>(m_tf.get()); }

Classification Document::classify(const TransferFunction& tf) const {
    if (!m_volume || m_volume->fieldCount() == 0) return Classification::refused(tr("No volume is open."));
    return tf.classification({*m_volume, &m_derived});
}

void Document::editTransferFunction(std::unique_ptr<TransferFunction> tf, const QString& text, EditPhase phase) {
    if (!tf) return;
    emit edited(phase);
    m_undo.push(new SetTransferFunctionCommand(this, m_tf, std::shared_ptr<const TransferFunction>(std::move(tf)), text, phase));
}

void Document::editClippingPlane(const ClippingPlane& clip, const QString& text, EditPhase phase) {
    ClippingPlanes planes = m_view.clipping;
    planes.activePlane() = clip;
    editClippingPlanes(planes, text, phase);
}

void Document::editClippingPlanes(const ClippingPlanes& planes, const QString& text, EditPhase phase) {
    emit edited(phase);
    m_undo.push(new SetClippingPlaneCommand(this, m_view.clipping, planes.normalised(), text, phase));
}

void Document::editCropBox(const CropBox& crop, const QString& text, EditPhase phase) {
    emit edited(phase);
    m_undo.push(new SetCropBoxCommand(this, m_view.crop, crop.normalised(), text, phase));
}

void Document::cropVolume(std::shared_ptr<const Volume> cropped, const std::array<int, 6>& range, const QString& text) {
    // In the source's grid: a crop of a crop adds up.
    std::array<int, 6> inSource = range;
    if (m_sourceCrop)
        for (std::size_t i = 0; i < 6; ++i) inSource[i] += (*m_sourceCrop)[i & ~std::size_t(1)];
    replaceVolume(std::move(cropped), range, inSource, m_source, text);
}

void Document::cropVolumeFromSource(std::shared_ptr<const Volume> boxed, const QString& source, const std::array<int, 6>& range,
                                    const QString& text) {
    replaceVolume(std::move(boxed), range, std::nullopt, source, text);
}

void Document::replaceVolume(std::shared_ptr<const Volume> volume, const std::array<int, 6>& range,
                             const std::optional<std::array<int, 6>>& sourceCrop, const QString& source, const QString& text) {
    if (!m_volume || !volume) return;
    CropVolumeCommand::State before{m_volume, m_view, m_sourceCrop, m_source};
    CropVolumeCommand::State after{std::move(volume), m_view, sourceCrop, source};
    after.view.crop = CropBox{};
    // The centred frame moves to the new volume's centre: the plane keeps its place in the patient.
    const auto& d = m_volume->dimensions();
    const auto& s = m_volume->spacing();
    QVector3D shift;
    for (int a = 0; a < 3; ++a)
        shift[a] = float((double(range[std::size_t(2 * a)] + range[std::size_t(2 * a + 1)] + 1) * 0.5 - double(d[std::size_t(a)]) * 0.5) *
                         s[std::size_t(a)]);
    for (ClippingPlane& plane : after.view.clipping.planes) plane.offset -= QVector3D::dotProduct(plane.normal, shift);
    emit edited(EditPhase::Single);
    m_undo.push(new CropVolumeCommand(this, std::move(before), std::move(after), text));
}

int Document::saveToHistory(const QImage& snapshot, const QString& label) {
    auto* cmd = new AddHistoryNodeCommand(this, m_history.currentId(), m_tf, snapshot, label);
    m_undo.push(cmd);
    return cmd->nodeId();
}

int Document::saveToHistory(std::shared_ptr<const TransferFunction> tf, const QImage& snapshot, const QString& label) {
    if (!tf) return -1;
    auto* cmd = new AddHistoryNodeCommand(this, m_history.currentId(), std::move(tf), snapshot, label);
    m_undo.push(cmd);
    return cmd->nodeId();
}

void Document::restoreHistoryNode(int id) {
    const HistoryNode* node = m_history.node(id);
    if (!node || !node->tf) return;
    UndoMacroGuard guard(&m_undo, tr("Restore saved transfer function"));
    m_undo.push(new SetTransferFunctionCommand(this, m_tf, node->tf, tr("Restore saved transfer function"), EditPhase::Single));
    m_undo.push(new SetCurrentHistoryNodeCommand(this, id));
}

void Document::deleteHistoryBranch(int id) {
    if (!m_history.node(id)) return;
    m_undo.push(new DeleteHistoryBranchCommand(this, id));
}

void Document::setActiveField(int field) {
    if (!m_volume || field < 0 || field >= m_volume->fieldCount() || field == m_view.field) return;
    const QString name = m_volume->field(field).name().isEmpty() ? tr("field %1").arg(field) : m_volume->field(field).name();
    UndoMacroGuard guard(&m_undo, tr("Work on %1").arg(name));
    m_undo.push(new SetActiveFieldCommand(this, m_view.field, field, tr("Work on %1").arg(name)));
    if (const auto* one = transferFunction1D(); one && one->field() != field) {
        auto tf = std::make_shared<TransferFunction1D>(TransferFunction1D::defaultFor(m_volume->field(field), m_volume->modality));
        tf->setField(field);
        m_undo.push(new SetTransferFunctionCommand(this, m_tf, tf, tr("Work on %1").arg(name), EditPhase::Single));
    }
}

void Document::applyActiveField(CommandKey, int field) {
    m_view.field = field;
    emit viewStateChanged();
}

void Document::setCamera(const Camera& camera) {
    if (camera == m_view.camera) return;
    m_view.camera = camera;
    emit viewStateChanged();
}

QString Document::volumeChecksum() const {
    if (!m_checksum.isEmpty() || !m_volume) return m_checksum;
    QCryptographicHash hash(QCryptographicHash::Sha1);
    const auto& d = m_volume->dimensions();
    hash.addData(QByteArray::number(d[0]) + 'x' + QByteArray::number(d[1]) + 'x' + QByteArray::number(d[2]));
    for (int i = 0; i < m_volume->fieldCount(); ++i) {
        const ScalarField& f = m_volume->field(i);
        hash.addData(scalarTypeName(f.type()).toLatin1());
        hash.addData(QByteArrayView(static_cast<const char*>(f.data()), qsizetype(f.byteSize())));
    }
    m_checksum = QStringLiteral("sha1:") + QString::fromLatin1(hash.result().toHex());
    return m_checksum;
}

bool Document::restoreState(std::unique_ptr<TransferFunction> tf, const ViewState& view, const QJsonObject& history, const QJsonObject& derived,
                            QString* error, QStringList* notes) {
    HistoryTree checked;
    if (!checked.fromJson(history, error, notes)) return false;
    if (!derived.isEmpty() && m_volume) {
        // Checked on a scratch store first, so that a broken entry changes nothing.
        DerivedData scratch;
        scratch.reset(m_volume);
        if (!scratch.restorePersistent(derived, error)) return false;
    }
    m_undo.clear();
    m_history.fromJson(history, nullptr);
    if (!derived.isEmpty() && m_volume) m_derived.restorePersistent(derived, nullptr);
    if (tf) m_tf = std::shared_ptr<const TransferFunction>(std::move(tf));
    m_view = view;
    if (!m_volume || m_view.field >= m_volume->fieldCount()) m_view.field = 0;
    emit transferFunctionChanged();
    emit viewStateChanged();
    return true;
}

void Document::restoreState(std::unique_ptr<TransferFunction> tf, const ViewState& view) {
    m_undo.clear();
    if (tf) m_tf = std::shared_ptr<const TransferFunction>(std::move(tf));
    m_view = view;
    if (!m_volume || m_view.field >= m_volume->fieldCount()) m_view.field = 0;
    emit transferFunctionChanged();
    emit viewStateChanged();
}

void Document::applyTransferFunction(CommandKey, std::shared_ptr<const TransferFunction> tf) {
    m_tf = std::move(tf);
    emit transferFunctionChanged();
}

void Document::applyClippingPlanes(CommandKey, const ClippingPlanes& planes) {
    m_view.clipping = planes;
    emit viewStateChanged();
}

void Document::applyVolume(CommandKey, std::shared_ptr<const Volume> volume, const ViewState& view,
                           const std::optional<std::array<int, 6>>& sourceCrop, const QString& source) {
    m_volume = std::move(volume);
    m_source = source;
    m_derived.reset(m_volume);
    m_view = view;
    m_sourceCrop = sourceCrop;
    m_checksum.clear();
    emit volumeChanged();
    emit viewStateChanged();
}

void Document::applyCropBox(CommandKey, const CropBox& crop) {
    m_view.crop = crop;
    emit viewStateChanged();
}

}  // namespace tfd
