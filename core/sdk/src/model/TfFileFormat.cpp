#include "tfd/TfFileFormat.h"

#include <algorithm>
#include <mutex>

namespace tfd {

namespace {

struct Registry {
    std::mutex mutex;
    std::vector<TfFileFormat> formats;
};

Registry& registry() {
    static Registry r;
    return r;
}

// The longest of a format's suffixes that `path` ends with (0: none).
qsizetype matchLength(const TfFileFormat& f, const QString& lowerPath) {
    qsizetype best = 0;
    for (const QString& s : f.suffixes)
        if (lowerPath.endsWith(s)) best = std::max(best, s.size());
    return best;
}

}  // namespace

bool TfFileFormat::canWrite(const TransferFunction& tf, const ClassifyContext* context) const {
    if (!write) return false;
    return holds ? holds(tf, context) : tf.kind() == kind;
}

void TfFileFormat::add(TfFileFormat format) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    std::erase_if(r.formats, [&](const TfFileFormat& f) { return f.name == format.name && f.kind == format.kind; });
    r.formats.push_back(std::move(format));
}

void TfFileFormat::removeKind(const QString& kind) {
    if (kind.isEmpty()) return;  // the host's formats stay
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    std::erase_if(r.formats, [&](const TfFileFormat& f) { return f.kind == kind; });
}

std::vector<TfFileFormat> TfFileFormat::forPath(const QString& path) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    const QString p = path.toLower();
    std::vector<std::pair<qsizetype, const TfFileFormat*>> found;
    for (const TfFileFormat& f : r.formats)
        if (const qsizetype n = matchLength(f, p)) found.emplace_back(n, &f);
    // ".vp.json" before ".json", then a plugin's before the host's.
    std::stable_sort(found.begin(), found.end(),
                     [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second->priority > b.second->priority; });
    std::vector<TfFileFormat> out;
    for (const auto& [length, f] : found) out.push_back(*f);
    return out;
}

std::vector<TfFileFormat> TfFileFormat::byName(const QString& name) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    std::vector<TfFileFormat> out;
    for (const TfFileFormat& f : r.formats)
        if (f.name == name) out.push_back(f);
    std::stable_sort(out.begin(), out.end(), [](const TfFileFormat& a, const TfFileFormat& b) { return a.priority > b.priority; });
    return out;
}

std::vector<TfFileFormat> TfFileFormat::all() {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    return r.formats;
}

}  // namespace tfd
