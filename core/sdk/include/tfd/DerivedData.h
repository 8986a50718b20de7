#pragma once
/// @file
/// Derived data: what designers compute from the volume and share (gradient magnitude, second
/// derivative, map coordinates, analyses). The document owns one store per volume; a new volume
/// drops everything in it. Items are immutable once stored, so readers on any thread share them.

#include "tfd/Volume.h"
#include "tfd/tfcore_export.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

namespace tfd {

/// Anything a designer derives from the volume and wants to share or keep: a per-voxel field
/// (DerivedField) or a plugin's own result (an analysis), subclassed by the plugin.
class TFCORE_EXPORT DerivedItem {
public:
    virtual ~DerivedItem();
    /// Memory held, for the user and for eviction decisions.
    virtual std::size_t byteSize() const { return 0; }
};

/// A per-voxel quantity over the volume's grid (x fastest, as Volume::index), with 1 to 4
/// components. UInt16 storage holds each component quantised over its range:
/// value = range.min + raw / 65535 * range.span(). Float32 holds values as they are.
class TFCORE_EXPORT DerivedField final : public DerivedItem {
public:
    enum class Storage { Float32, UInt16 };

    DerivedField(Volume::Dimensions dims, int components, Storage storage);

    const Volume::Dimensions& dimensions() const { return m_dims; }
    std::size_t voxelCount() const { return m_voxels; }
    int components() const { return m_components; }
    Storage storage() const { return m_storage; }
    std::size_t byteSize() const override;

    /// Raw storage, `components` values per voxel, interleaved.
    float* floats() { return m_floats.data(); }
    const float* floats() const { return m_floats.data(); }
    std::uint16_t* words() { return m_words.data(); }
    const std::uint16_t* words() const { return m_words.data(); }

    /// The value of one component at one voxel, in the quantity's units.
    float value(std::size_t voxel, int component = 0) const {
        const std::size_t i = voxel * std::size_t(m_components) + std::size_t(component);
        if (m_storage == Storage::Float32) return m_floats[i];
        const ValueRange& r = m_ranges[std::size_t(component)];
        return float(r.min + double(m_words[i]) * (r.span() / 65535.0));
    }
    /// UInt16: the range the words are quantised over (set before filling). Float32: the values'
    /// range (measured by measureRanges()).
    const ValueRange& range(int component = 0) const { return m_ranges[std::size_t(component)]; }
    void setRange(int component, ValueRange range) { m_ranges[std::size_t(component)] = range; }
    /// Float32: measures each component's range over the finite values.
    void measureRanges();
    /// Quantises `value` into a word over a component's range (UInt16 storage).
    std::uint16_t quantise(float value, int component = 0) const;

    /// What the field is, for the user ("gradient magnitude, kernel 0.5 voxels").
    QString description;
    /// What its producer needs to read it back (e.g. the map topology); saved with it.
    QJsonObject meta;
    /// Kept with the session (costly to recompute); others are recomputed on demand.
    bool persistent = false;

    /// zlib-compressed, base64 data plus the layout; fromJson checks sizes against `dims`.
    QJsonObject toJson() const;
    static std::shared_ptr<DerivedField> fromJson(const QJsonObject& json, QString* error);

private:
    Volume::Dimensions m_dims;
    std::size_t m_voxels;
    int m_components;
    Storage m_storage;
    std::vector<float> m_floats;
    std::vector<std::uint16_t> m_words;
    std::vector<ValueRange> m_ranges;
};

/// The document's store of derived items for its current volume. Thread-safe: jobs on the job
/// runner read and fill it.
class TFCORE_EXPORT DerivedData {
public:
    using Compute = std::function<std::shared_ptr<const DerivedItem>()>;
    using ChangeCallback = std::function<void(const QString& key)>;

    DerivedData();
    ~DerivedData();
    DerivedData(const DerivedData&) = delete;
    DerivedData& operator=(const DerivedData&) = delete;

    /// The volume items belong to; a different one drops every item (in-flight computations
    /// for the old volume still return their result to their caller, but it is not stored).
    void reset(const std::shared_ptr<const Volume>& volume);
    bool isFor(const std::shared_ptr<const Volume>& volume) const;

    std::shared_ptr<const DerivedItem> find(const QString& key) const;
    template <class T>
    std::shared_ptr<const T> find(const QString& key) const {
        return std::dynamic_pointer_cast<const T>(find(key));
    }
    /// Stores `item` under `key` when `volume` is the store's volume; returns whether it did.
    bool insert(const std::shared_ptr<const Volume>& volume, const QString& key, std::shared_ptr<const DerivedItem> item);
    void remove(const QString& key);

    /// The item under `key`, computed by `compute` on the calling thread when absent. A thread
    /// asking for a key another thread is computing waits for that result instead of computing it
    /// twice. An exception from `compute` (cancellation) leaves nothing stored and propagates.
    std::shared_ptr<const DerivedItem> obtain(const std::shared_ptr<const Volume>& volume, const QString& key, const Compute& compute);
    template <class T>
    std::shared_ptr<const T> obtain(const std::shared_ptr<const Volume>& volume, const QString& key,
                                    const std::function<std::shared_ptr<const T>()>& compute) {
        return std::dynamic_pointer_cast<const T>(obtain(volume, key, Compute([&compute] { return std::shared_ptr<const DerivedItem>(compute()); })));
    }

    QStringList keys() const;
    std::size_t byteSize() const;

    /// The persistent fields, for the session: { key: field JSON }.
    QJsonObject persistentToJson() const;
    /// Puts persistent fields back (the session's volume is open); fields whose grid is not the
    /// volume's are refused with the key named in `error`, and nothing is stored.
    bool restorePersistent(const QJsonObject& json, QString* error);

    /// Called (on the thread that changed the store) with the key inserted or removed; an empty
    /// key after reset().
    void setChangeCallback(ChangeCallback callback);

private:
    void notify(const QString& key) const;
    mutable std::mutex m_mutex;
    std::condition_variable m_done;
    std::weak_ptr<const Volume> m_volume;
    std::map<QString, std::shared_ptr<const DerivedItem>> m_items;
    std::set<QString> m_inFlight;
    ChangeCallback m_callback;
};

}  // namespace tfd
