#include "tfd/KindFileFormats.h"

#include <algorithm>
#include <mutex>

namespace tfd {

namespace {

struct Registry {
    std::mutex mutex;
    std::vector<KindFileFormat> formats;
    std::optional<SeparableGradientKind> separable;
};

Registry& registry() {
    static Registry r;
    return r;
}

}  // namespace

void KindFileFormat::add(KindFileFormat format) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    std::erase_if(r.formats, [&](const KindFileFormat& f) { return f.name == format.name; });
    r.formats.push_back(std::move(format));
}

void KindFileFormat::removeKind(const QString& kind) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    std::erase_if(r.formats, [&](const KindFileFormat& f) { return f.kind == kind; });
    if (r.separable && r.separable->kind == kind) r.separable.reset();
}

std::optional<KindFileFormat> KindFileFormat::forPath(const QString& path) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    const QString p = path.toLower();
    // The longest matching suffix wins (".tf2d.py" before ".py").
    const KindFileFormat* best = nullptr;
    qsizetype bestLength = 0;
    for (const KindFileFormat& f : r.formats)
        for (const QString& s : f.suffixes)
            if (p.endsWith(s) && s.size() > bestLength) best = &f, bestLength = s.size();
    return best ? std::optional<KindFileFormat>(*best) : std::nullopt;
}

std::optional<KindFileFormat> KindFileFormat::byName(const QString& name) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    for (const KindFileFormat& f : r.formats)
        if (f.name == name) return f;
    return std::nullopt;
}

std::vector<KindFileFormat> KindFileFormat::all() {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    return r.formats;
}

void SeparableGradientKind::set(SeparableGradientKind kind) {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    r.separable = std::move(kind);
}

std::optional<SeparableGradientKind> SeparableGradientKind::current() {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    return r.separable;
}

}  // namespace tfd
