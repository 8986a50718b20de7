#include "tfd/MemoryAccount.h"

#include "tfd/DerivedData.h"
#include "tfd/Volume.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>

#include <algorithm>

namespace tfd {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("tfd::MemoryAccount", text); }

QString mib(std::size_t bytes) { return QString::number(double(bytes) / (1024.0 * 1024.0), 'f', 1); }

// A field of /proc/self/status in kB ("VmHWM:   123456 kB"), in bytes.
std::size_t statusBytes(const char* key) {
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly)) return 0;
    const QByteArray prefix = QByteArray(key) + ':';
    for (const QByteArray& line : status.readAll().split('\n'))
        if (line.startsWith(prefix)) return std::size_t(line.mid(prefix.size()).trimmed().split(' ').value(0).toULongLong()) * 1024;
    return 0;
}

}  // namespace

void MemoryAccount::add(const QString& what, std::size_t bytes, bool texture) {
    if (bytes) m_items.push_back({what, bytes, texture});
}

void MemoryAccount::addVolume(const Volume& volume) {
    for (int i = 0; i < volume.fieldCount(); ++i) {
        const ScalarField& f = volume.field(i);
        add(tr("field \"%1\" (%2)").arg(f.name(), scalarTypeName(f.type())), f.byteSize());
        add(tr("field \"%1\": normalised 16-bit copy").arg(f.name()), f.cacheBytes());
    }
}

void MemoryAccount::addDerived(const DerivedData& derived) {
    for (const QString& key : derived.keys())
        if (const auto item = derived.find(key)) add(tr("derived: %1").arg(key), item->byteSize());
}

std::size_t MemoryAccount::total() const {
    std::size_t n = 0;
    for (const Item& i : m_items) n += i.bytes;
    return n;
}

std::size_t MemoryAccount::textureTotal() const {
    std::size_t n = 0;
    for (const Item& i : m_items)
        if (i.texture) n += i.bytes;
    return n;
}

QJsonObject MemoryAccount::toJson() const {
    QJsonArray items;
    for (const Item& i : m_items) items.append(QJsonObject{{"what", i.what}, {"bytes", double(i.bytes)}, {"texture", i.texture}});
    return {{"items", items},
            {"totalBytes", double(total())},
            {"textureBytes", double(textureTotal())},
            {"residentBytes", double(residentBytes())},
            {"peakResidentBytes", double(peakResidentBytes())}};
}

QStringList MemoryAccount::toLines() const {
    QStringList lines;
    for (const Item& i : m_items) lines << tr("  %1 MiB  %2%3").arg(mib(i.bytes), 8).arg(i.what, i.texture ? tr(" (texture)") : QString());
    lines << tr("  %1 MiB  accounted for (%2 MiB in textures)").arg(mib(total()), 8).arg(mib(textureTotal()));
    lines << tr("  process: %1 MiB resident, %2 MiB at the peak").arg(mib(residentBytes()), mib(peakResidentBytes()));
    return lines;
}

std::size_t MemoryAccount::residentBytes() { return statusBytes("VmRSS"); }
// The kernel updates the high-water mark lazily: it can read a little below the current size.
std::size_t MemoryAccount::peakResidentBytes() { return std::max(statusBytes("VmHWM"), statusBytes("VmRSS")); }

}  // namespace tfd
