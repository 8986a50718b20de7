#pragma once
// Where the memory for an open volume goes: every copy the app or the CLI holds (the voxels of
// each field, their caches, the derived fields, the renderer's textures and its own copies), by
// what it is. `tfdesigner-cli info --memory`, `bench-render --json` and Help > Memory show it;
// the benchmarks of issue 24 read it beside the process's peak resident size.

#include "tfd/tfhost_export.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <cstddef>
#include <vector>

namespace tfd {

class DerivedData;
class Volume;

class TFHOST_EXPORT MemoryAccount {
public:
    struct Item {
        QString what;
        std::size_t bytes = 0;
        // On the GPU: device memory on a hardware GPU, process memory under a software rasteriser.
        bool texture = false;
    };

    void add(const QString& what, std::size_t bytes, bool texture = false);
    // Each field's voxels and its cache (normalised words), when present.
    void addVolume(const Volume& volume);
    // Each derived item, by its key.
    void addDerived(const DerivedData& derived);

    const std::vector<Item>& items() const { return m_items; }
    std::size_t total() const;
    std::size_t textureTotal() const;

    // {"items": [{what, bytes, texture}], "totalBytes", "textureBytes", "residentBytes", "peakResidentBytes"}.
    QJsonObject toJson() const;
    // One line an item, then the totals and the process's resident sizes, in MiB.
    QStringList toLines() const;

    // The process's resident set now and at its peak (VmRSS, VmHWM; 0 where /proc is absent).
    static std::size_t residentBytes();
    static std::size_t peakResidentBytes();

private:
    std::vector<Item> m_items;
};

}  // namespace tfd
