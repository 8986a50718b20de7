#include "tfd/DerivedData.h"
#include "tfd/Translate.h"

#include <QByteArray>
#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace tfd {

namespace {

QString tr(const char* text) { return translateFirst({"tfd::DerivedData", "tfd::DerivedField", "tfd"}, text); }

bool sameOwner(const std::weak_ptr<const Volume>& a, const std::shared_ptr<const Volume>& b) { return b && !a.owner_before(b) && !b.owner_before(a); }

}  // namespace

DerivedItem::~DerivedItem() = default;

DerivedField::DerivedField(Volume::Dimensions dims, int components, Storage storage)
    : m_dims(dims),
      m_voxels(Volume::checkedVoxelCount(dims)),
      m_components(std::clamp(components, 1, 4)),
      m_storage(storage),
      m_ranges(std::size_t(m_components), ValueRange{0.0, 1.0}) {
    const std::size_t n = m_voxels * std::size_t(m_components);
    if (storage == Storage::Float32)
        m_floats.assign(n, 0.f);
    else
        m_words.assign(n, 0);
}

std::size_t DerivedField::byteSize() const { return m_floats.size() * sizeof(float) + m_words.size() * sizeof(std::uint16_t); }

void DerivedField::measureRanges() {
    if (m_storage != Storage::Float32) return;
    for (int c = 0; c < m_components; ++c) {
        float lo = std::numeric_limits<float>::max(), hi = -std::numeric_limits<float>::max();
        for (std::size_t i = std::size_t(c); i < m_floats.size(); i += std::size_t(m_components)) {
            const float v = m_floats[i];
            if (!std::isfinite(v)) continue;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        m_ranges[std::size_t(c)] = lo <= hi ? ValueRange{lo, hi} : ValueRange{0.0, 1.0};
    }
}

std::uint16_t DerivedField::quantise(float value, int component) const {
    const ValueRange& r = m_ranges[std::size_t(component)];
    if (!std::isfinite(value) || !(r.span() > 0)) return 0;
    return std::uint16_t(std::lround(std::clamp((double(value) - r.min) / r.span(), 0.0, 1.0) * 65535.0));
}

QJsonObject DerivedField::toJson() const {
    const QByteArray raw = m_storage == Storage::Float32
                               ? QByteArray::fromRawData(reinterpret_cast<const char*>(m_floats.data()), qsizetype(m_floats.size() * sizeof(float)))
                               : QByteArray::fromRawData(reinterpret_cast<const char*>(m_words.data()),
                                                         qsizetype(m_words.size() * sizeof(std::uint16_t)));
    QJsonArray ranges;
    for (const ValueRange& r : m_ranges) ranges.append(QJsonArray{r.min, r.max});
    return {{"dimensions", QJsonArray{m_dims[0], m_dims[1], m_dims[2]}},
            {"components", m_components},
            {"storage", m_storage == Storage::Float32 ? "float32" : "uint16"},
            {"ranges", ranges},
            {"description", description},
            {"meta", meta},
            // Little-endian as the machines it runs on; zlib keeps a mostly-background field small.
            {"data", QString::fromLatin1(qCompress(raw, 6).toBase64())}};
}

std::shared_ptr<DerivedField> DerivedField::fromJson(const QJsonObject& json, QString* error) {
    auto fail = [&](const QString& why) -> std::shared_ptr<DerivedField> {
        if (error) *error = why;
        return nullptr;
    };
    const QJsonArray d = json.value("dimensions").toArray();
    if (d.size() != 3) return fail(tr("a derived field without three dimensions"));
    const Volume::Dimensions dims{d[0].toInt(), d[1].toInt(), d[2].toInt()};
    const int components = json.value("components").toInt();
    const QString storage = json.value("storage").toString();
    if (components < 1 || components > 4) return fail(tr("a derived field with %1 components (1 to 4)").arg(components));
    if (storage != QLatin1String("float32") && storage != QLatin1String("uint16"))
        return fail(tr("a derived field of unknown storage \"%1\"").arg(storage));
    std::shared_ptr<DerivedField> f;
    try {
        f = std::make_shared<DerivedField>(dims, components, storage == QLatin1String("float32") ? Storage::Float32 : Storage::UInt16);
    } catch (const std::exception& e) {
        return fail(QString::fromUtf8(e.what()));
    }
    const QByteArray raw = qUncompress(QByteArray::fromBase64(json.value("data").toString().toLatin1()));
    if (std::size_t(raw.size()) != f->byteSize())
        return fail(tr("a derived field holding %1 bytes where its layout needs %2").arg(raw.size()).arg(f->byteSize()));
    if (f->m_storage == Storage::Float32)
        std::memcpy(f->m_floats.data(), raw.constData(), f->byteSize());
    else
        std::memcpy(f->m_words.data(), raw.constData(), f->byteSize());
    const QJsonArray ranges = json.value("ranges").toArray();
    for (int c = 0; c < components && c < ranges.size(); ++c) {
        const QJsonArray r = ranges[c].toArray();
        f->m_ranges[std::size_t(c)] = {r.at(0).toDouble(0.0), r.at(1).toDouble(1.0)};
    }
    f->description = json.value("description").toString();
    f->meta = json.value("meta").toObject();
    f->persistent = true;
    return f;
}

DerivedData::DerivedData() = default;
DerivedData::~DerivedData() = default;

void DerivedData::reset(const std::shared_ptr<const Volume>& volume) {
    {
        std::lock_guard lock(m_mutex);
        m_volume = volume;
        m_items.clear();
    }
    notify({});
}

bool DerivedData::isFor(const std::shared_ptr<const Volume>& volume) const {
    std::lock_guard lock(m_mutex);
    return sameOwner(m_volume, volume);
}

std::shared_ptr<const DerivedItem> DerivedData::find(const QString& key) const {
    std::lock_guard lock(m_mutex);
    const auto it = m_items.find(key);
    return it == m_items.end() ? nullptr : it->second;
}

bool DerivedData::insert(const std::shared_ptr<const Volume>& volume, const QString& key, std::shared_ptr<const DerivedItem> item) {
    {
        std::lock_guard lock(m_mutex);
        if (!item || !sameOwner(m_volume, volume)) return false;
        m_items[key] = std::move(item);
    }
    notify(key);
    return true;
}

void DerivedData::remove(const QString& key) {
    {
        std::lock_guard lock(m_mutex);
        if (!m_items.erase(key)) return;
    }
    notify(key);
}

std::shared_ptr<const DerivedItem> DerivedData::obtain(const std::shared_ptr<const Volume>& volume, const QString& key, const Compute& compute) {
    {
        std::unique_lock lock(m_mutex);
        for (;;) {
            if (!sameOwner(m_volume, volume)) break;  // another volume's item: computed, not stored
            if (const auto it = m_items.find(key); it != m_items.end()) return it->second;
            if (!m_inFlight.count(key)) {
                m_inFlight.insert(key);
                break;
            }
            m_done.wait(lock);
        }
    }
    const bool mine = isFor(volume);
    std::shared_ptr<const DerivedItem> item;
    try {
        item = compute();
    } catch (...) {
        if (mine) {
            std::lock_guard lock(m_mutex);
            m_inFlight.erase(key);
            m_done.notify_all();
        }
        throw;
    }
    if (mine) {
        bool stored = false;
        {
            std::lock_guard lock(m_mutex);
            m_inFlight.erase(key);
            if (item && sameOwner(m_volume, volume)) {
                m_items[key] = item;
                stored = true;
            }
            m_done.notify_all();
        }
        if (stored) notify(key);
    }
    return item;
}

QStringList DerivedData::keys() const {
    std::lock_guard lock(m_mutex);
    QStringList out;
    for (const auto& [key, item] : m_items) out << key;
    return out;
}

std::size_t DerivedData::byteSize() const {
    std::lock_guard lock(m_mutex);
    std::size_t total = 0;
    for (const auto& [key, item] : m_items) total += item->byteSize();
    return total;
}

QJsonObject DerivedData::persistentToJson() const {
    std::lock_guard lock(m_mutex);
    QJsonObject out;
    for (const auto& [key, item] : m_items)
        if (const auto* field = dynamic_cast<const DerivedField*>(item.get()); field && field->persistent) out.insert(key, field->toJson());
    return out;
}

bool DerivedData::restorePersistent(const QJsonObject& json, QString* error) {
    const auto volume = [this] {
        std::lock_guard lock(m_mutex);
        return m_volume.lock();
    }();
    std::vector<std::pair<QString, std::shared_ptr<DerivedField>>> fields;
    for (auto it = json.begin(); it != json.end(); ++it) {
        QString why;
        auto field = DerivedField::fromJson(it.value().toObject(), &why);
        if (field && (!volume || field->dimensions() != volume->dimensions())) why = tr("its grid is not the volume's"), field.reset();
        if (!field) {
            if (error) *error = tr("derived data \"%1\": %2").arg(it.key(), why);
            return false;
        }
        fields.emplace_back(it.key(), std::move(field));
    }
    for (auto& [key, field] : fields) insert(volume, key, std::move(field));
    return true;
}

void DerivedData::setChangeCallback(ChangeCallback callback) {
    std::lock_guard lock(m_mutex);
    m_callback = std::move(callback);
}

void DerivedData::notify(const QString& key) const {
    ChangeCallback callback;
    {
        std::lock_guard lock(m_mutex);
        callback = m_callback;
    }
    if (callback) callback(key);
}

}  // namespace tfd
