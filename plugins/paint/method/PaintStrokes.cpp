#include "PaintStrokes.h"

#include "tfd/Translate.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace tfd::paint {

namespace {
// lupdate files these under StrokeMask (the members that call them).
QString tr(const char* text) { return translateFirst({"tfd::paint::StrokeMask", "StrokeMask"}, text); }
}  // namespace

StrokeMask::StrokeMask(const Volume::Dimensions& dims)
    : m_dims(dims), m_labels(std::make_shared<std::vector<std::uint8_t>>(Volume::checkedVoxelCount(dims), std::uint8_t(0))) {}

void StrokeMask::set(std::size_t voxel, std::uint8_t label, std::vector<VoxelChange>* changes) {
    std::uint8_t& v = (*m_labels)[voxel];
    if (v == label) return;
    if (changes) changes->push_back({voxel, v, label});
    m_keep += (label == kKeep) - (v == kKeep);
    m_hide += (label == kHide) - (v == kHide);
    v = label;
}

void StrokeMask::dab(const Volume& volume, const QVector3D& centre, int axis, double radiusMm, std::uint8_t label,
                     std::vector<VoxelChange>* changes) {
    if (m_labels->empty() || axis < 0 || axis > 2) return;
    const auto& sp = volume.spacing();
    // The slice through the centre, and the disc's two in-plane axes.
    const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
    const int slice = int(std::lround(centre[axis]));
    if (slice < 0 || slice >= m_dims[axis]) return;
    const double cu = centre[u], cv = centre[v];
    const double ru = std::max(0.5, radiusMm / sp[std::size_t(u)]), rv = std::max(0.5, radiusMm / sp[std::size_t(v)]);
    const int u0 = std::max(0, int(std::ceil(cu - ru))), u1 = std::min(m_dims[u] - 1, int(std::floor(cu + ru)));
    const int v0 = std::max(0, int(std::ceil(cv - rv))), v1 = std::min(m_dims[v] - 1, int(std::floor(cv + rv)));
    int at[3];
    at[axis] = slice;
    for (int b = v0; b <= v1; ++b)
        for (int a = u0; a <= u1; ++a) {
            const double du = (a - cu) / ru, dv = (b - cv) / rv;
            if (du * du + dv * dv > 1.0) continue;
            at[u] = a;
            at[v] = b;
            set(volume.index(at[0], at[1], at[2]), label, changes);
        }
}

void StrokeMask::line(const Volume& volume, const QVector3D& from, const QVector3D& to, int axis, double radiusMm, std::uint8_t label,
                      std::vector<VoxelChange>* changes) {
    const auto& sp = volume.spacing();
    const QVector3D d = to - from;
    const double mm = std::sqrt(std::pow(d.x() * sp[0], 2) + std::pow(d.y() * sp[1], 2) + std::pow(d.z() * sp[2], 2));
    const int steps = std::max(1, int(std::ceil(mm / std::max(0.25, 0.5 * radiusMm))));
    for (int i = 1; i <= steps; ++i) dab(volume, from + d * (float(i) / float(steps)), axis, radiusMm, label, changes);
}

void StrokeMask::revert(const std::vector<VoxelChange>& changes) {
    for (auto it = changes.rbegin(); it != changes.rend(); ++it) set(it->voxel, it->before, nullptr);
}

void StrokeMask::reapply(const std::vector<VoxelChange>& changes) {
    for (const VoxelChange& c : changes) set(c.voxel, c.after, nullptr);
}

void StrokeMask::clear() {
    std::fill(m_labels->begin(), m_labels->end(), std::uint8_t(0));
    m_keep = m_hide = 0;
}

void StrokeMask::count() {
    m_keep = std::size_t(std::count(m_labels->begin(), m_labels->end(), std::uint8_t(kKeep)));
    m_hide = std::size_t(std::count(m_labels->begin(), m_labels->end(), std::uint8_t(kHide)));
}

std::vector<std::size_t> StrokeMask::voxelsOf(std::uint8_t label) const {
    std::vector<std::size_t> out;
    const auto& l = *m_labels;
    for (std::size_t i = 0; i < l.size(); ++i)
        if (l[i] == label) out.push_back(i);
    return out;
}

QJsonObject StrokeMask::toJson() const {
    const QByteArray raw = QByteArray::fromRawData(reinterpret_cast<const char*>(m_labels->data()), qsizetype(m_labels->size()));
    return {{"dims", QJsonArray{m_dims[0], m_dims[1], m_dims[2]}},
            {"keep", qint64(m_keep)},
            {"hide", qint64(m_hide)},
            {"labels", QString::fromLatin1(qCompress(raw, 9).toBase64())}};
}

std::optional<StrokeMask> StrokeMask::fromJson(const QJsonObject& json, const Volume::Dimensions& dims, QString* error) {
    const QJsonArray d = json.value("dims").toArray();
    const Volume::Dimensions saved{d.at(0).toInt(), d.at(1).toInt(), d.at(2).toInt()};
    if (saved != dims) {
        if (error)
            *error = tr("The strokes were painted on a %1 x %2 x %3 grid; this volume is %4 x %5 x %6.")
                         .arg(saved[0])
                         .arg(saved[1])
                         .arg(saved[2])
                         .arg(dims[0])
                         .arg(dims[1])
                         .arg(dims[2]);
        return std::nullopt;
    }
    StrokeMask mask(dims);
    const QByteArray raw = qUncompress(QByteArray::fromBase64(json.value("labels").toString().toLatin1()));
    if (std::size_t(raw.size()) != mask.m_labels->size()) {
        if (error) *error = tr("The strokes' data is damaged (%1 bytes for %2 voxels).").arg(raw.size()).arg(mask.m_labels->size());
        return std::nullopt;
    }
    std::copy(raw.begin(), raw.end(), reinterpret_cast<char*>(mask.m_labels->data()));
    for (std::uint8_t& v : *mask.m_labels)
        if (v > kHide) v = kUnpainted;
    mask.count();
    return mask;
}

std::optional<StrokeMask> StrokeMask::fromVolumes(const Volume& volume, const Volume* keep, const Volume* hide, QString* error) {
    StrokeMask mask(volume.dimensions());
    for (const Volume* m : {keep, hide}) {
        if (!m) continue;
        if (m->dimensions() != volume.dimensions()) {
            if (error)
                *error = tr("The mask is %1 x %2 x %3; the volume is %4 x %5 x %6. Masks must be on the volume's grid.")
                             .arg(m->dimensions()[0])
                             .arg(m->dimensions()[1])
                             .arg(m->dimensions()[2])
                             .arg(volume.dimensions()[0])
                             .arg(volume.dimensions()[1])
                             .arg(volume.dimensions()[2]);
            return std::nullopt;
        }
        const std::uint8_t label = m == keep ? kKeep : kHide;
        visitTyped(m->primary(), [&](const auto* p) {
            for (std::size_t i = 0; i < mask.m_labels->size(); ++i)
                if (const double x = double(p[i]); x != 0.0 && !std::isnan(x)) (*mask.m_labels)[i] = label;  // NaN is unpainted
        });
    }
    mask.count();
    return mask;
}

}  // namespace tfd::paint
