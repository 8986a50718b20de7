#include "VtkFormats.h"
#include "MemoryCheck.h"
#include "ReaderSupport.h"
#include "ReducedRead.h"

#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSaveFile>
#include <QXmlStreamReader>

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <type_traits>

namespace tfd::io {

namespace {

// --- Types ----------------------------------------------------------------------------------

enum class VtkType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

std::optional<VtkType> xmlType(const QString& name) {
    static const std::pair<const char*, VtkType> names[] = {{"Int8", VtkType::Int8},      {"UInt8", VtkType::UInt8},   {"Int16", VtkType::Int16},
                                                            {"UInt16", VtkType::UInt16},  {"Int32", VtkType::Int32},   {"UInt32", VtkType::UInt32},
                                                            {"Int64", VtkType::Int64},    {"UInt64", VtkType::UInt64}, {"Float32", VtkType::Float32},
                                                            {"Float64", VtkType::Float64}};
    for (const auto& [n, t] : names)
        if (name == QLatin1String(n)) return t;
    return std::nullopt;
}

std::optional<VtkType> legacyType(const QString& name) {
    static const std::pair<const char*, VtkType> names[] = {{"char", VtkType::Int8},
                                                            {"signed_char", VtkType::Int8},
                                                            {"unsigned_char", VtkType::UInt8},
                                                            {"short", VtkType::Int16},
                                                            {"unsigned_short", VtkType::UInt16},
                                                            {"int", VtkType::Int32},
                                                            {"unsigned_int", VtkType::UInt32},
                                                            {"long", VtkType::Int64},
                                                            {"unsigned_long", VtkType::UInt64},
                                                            {"vtktypeint64", VtkType::Int64},
                                                            {"vtktypeuint64", VtkType::UInt64},
                                                            {"float", VtkType::Float32},
                                                            {"double", VtkType::Float64}};
    for (const auto& [n, t] : names)
        if (name == QLatin1String(n)) return t;
    return std::nullopt;
}

std::size_t sizeOf(VtkType t) {
    switch (t) {
        case VtkType::Int8:
        case VtkType::UInt8: return 1;
        case VtkType::Int16:
        case VtkType::UInt16: return 2;
        case VtkType::Int32:
        case VtkType::UInt32:
        case VtkType::Float32: return 4;
        case VtkType::Int64:
        case VtkType::UInt64:
        case VtkType::Float64: return 8;
    }
    return 1;
}

// The field type a VTK type is kept in: itself, or float for the 64-bit types (renderers and
// TFs work in float; the volume's warnings say so).
ScalarType storedAs(VtkType t) {
    switch (t) {
        case VtkType::Int8: return ScalarType::Int8;
        case VtkType::UInt8: return ScalarType::UInt8;
        case VtkType::Int16: return ScalarType::Int16;
        case VtkType::UInt16: return ScalarType::UInt16;
        case VtkType::Int32: return ScalarType::Int32;
        case VtkType::UInt32: return ScalarType::UInt32;
        default: return ScalarType::Float32;
    }
}

bool narrowed(VtkType t) { return t == VtkType::Int64 || t == VtkType::UInt64 || t == VtkType::Float64; }

// --- Placing decoded values -----------------------------------------------------------------

// Where a piece's tuples go in the whole grid (x fastest in both).
struct PieceMap {
    std::array<int, 3> offset{0, 0, 0}, size{0, 0, 0};
    Volume::Dimensions whole{0, 0, 0};
    std::size_t tuples() const { return std::size_t(size[0]) * std::size_t(size[1]) * std::size_t(size[2]); }
    std::size_t target(std::size_t t) const {
        const std::size_t x = t % std::size_t(size[0]), y = (t / std::size_t(size[0])) % std::size_t(size[1]),
                          z = t / (std::size_t(size[0]) * std::size_t(size[1]));
        return (std::size_t(offset[0]) + x) +
               std::size_t(whole[0]) * ((std::size_t(offset[1]) + y) + std::size_t(whole[1]) * (std::size_t(offset[2]) + z));
    }
};

template <class T>
T load(const unsigned char* p, bool swap) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (swap) std::reverse(b, b + sizeof(T));
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

double valueAt(const unsigned char* p, VtkType t, bool swap) {
    switch (t) {
        case VtkType::Int8: return double(load<std::int8_t>(p, swap));
        case VtkType::UInt8: return double(load<std::uint8_t>(p, swap));
        case VtkType::Int16: return double(load<std::int16_t>(p, swap));
        case VtkType::UInt16: return double(load<std::uint16_t>(p, swap));
        case VtkType::Int32: return double(load<std::int32_t>(p, swap));
        case VtkType::UInt32: return double(load<std::uint32_t>(p, swap));
        case VtkType::Int64: return double(load<std::int64_t>(p, swap));
        case VtkType::UInt64: return double(load<std::uint64_t>(p, swap));
        case VtkType::Float32: return double(load<float>(p, swap));
        case VtkType::Float64: return load<double>(p, swap);
    }
    return 0.0;
}

// A value in the field's type: saturated at its limits (an ascii number out of range, a 64-bit
// value beyond float), NaN as 0 for integers; floats keep infinities and NaN.
template <class T>
T saturated(double v) {
    if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(v)) return T(v);
        return T(std::clamp(v, double(std::numeric_limits<T>::lowest()), double(std::numeric_limits<T>::max())));
    } else {
        if (std::isnan(v)) return T(0);
        return T(std::clamp(v, double(std::numeric_limits<T>::lowest()), double(std::numeric_limits<T>::max())));
    }
}

void store(ScalarField& f, std::size_t i, double v) {
    switch (f.type()) {
        case ScalarType::UInt8: f.as<std::uint8_t>()[i] = saturated<std::uint8_t>(v); break;
        case ScalarType::Int8: f.as<std::int8_t>()[i] = saturated<std::int8_t>(v); break;
        case ScalarType::UInt16: f.as<std::uint16_t>()[i] = saturated<std::uint16_t>(v); break;
        case ScalarType::Int16: f.as<std::int16_t>()[i] = saturated<std::int16_t>(v); break;
        case ScalarType::UInt32: f.as<std::uint32_t>()[i] = saturated<std::uint32_t>(v); break;
        case ScalarType::Int32: f.as<std::int32_t>()[i] = saturated<std::int32_t>(v); break;
        case ScalarType::Float32: f.as<float>()[i] = saturated<float>(v); break;
    }
}

// Decoded bytes of one array (tuples x components of `type`) into its fields, one per component.
void scatter(const unsigned char* bytes, VtkType type, bool swap, int components, const PieceMap& map, const std::vector<ScalarField*>& fields,
             JobControl& control) {
    const std::size_t size = sizeOf(type), n = map.tuples();
    for (std::size_t t = 0; t < n; ++t) {
        if ((t & 0xfffff) == 0) control.throwIfCancelled();
        const std::size_t target = map.target(t);
        for (int c = 0; c < components; ++c)
            store(*fields[std::size_t(c)], target, valueAt(bytes + (t * std::size_t(components) + std::size_t(c)) * size, type, swap));
    }
}

// --- Binary blocks (VTK's header + data, optionally zlib blocks) ----------------------------

struct BlockFormat {
    bool compressed = false;
    std::size_t headerSize = 4;  // UInt32 or UInt64 words
    bool swap = false;           // the file's byte order is not this machine's
};

std::uint64_t word(const unsigned char* p, const BlockFormat& f) {
    return f.headerSize == 8 ? load<std::uint64_t>(p, f.swap) : std::uint64_t(load<std::uint32_t>(p, f.swap));
}

// The header of a block stream at `data` (`available` bytes): its length and the decoded size it
// promises. Compressed: [blocks, block size, last block size, compressed size of each block].
struct BlockHeader {
    std::size_t length = 0;
    std::uint64_t blocks = 0, blockSize = 0, lastSize = 0, payload = 0, compressedTotal = 0;
    std::vector<std::uint64_t> compressedSizes;
};

BlockHeader readHeader(const unsigned char* data, std::size_t available, const BlockFormat& f, std::uint64_t expected, const QString& what) {
    BlockHeader h;
    const std::size_t hs = f.headerSize;
    if (!f.compressed) {
        if (available < hs) fail(tr("%1: truncated before its data's length.").arg(what));
        h.length = hs;
        h.payload = word(data, f);
        if (h.payload != expected) fail(tr("%1: its data claims %2 bytes where its size needs %3.").arg(what).arg(h.payload).arg(expected));
        return h;
    }
    if (available < 3 * hs) fail(tr("%1: truncated in its compression header.").arg(what));
    h.blocks = word(data, f), h.blockSize = word(data + hs, f), h.lastSize = word(data + 2 * hs, f);
    if (h.blocks == 0 && expected == 0) return h.length = 3 * hs, h;
    // The blocks must decode to exactly the array's size, and their sizes come from the file.
    if (h.blocks == 0 || h.blockSize == 0 || h.blocks > expected / h.blockSize + 2 || h.blocks > (available - 3 * hs) / hs)
        fail(tr("%1: its compression header (%2 blocks of %3 bytes) does not fit its size of %4 bytes.")
                 .arg(what)
                 .arg(h.blocks)
                 .arg(h.blockSize)
                 .arg(expected));
    const std::uint64_t last = h.lastSize == 0 ? h.blockSize : h.lastSize;
    if (last > h.blockSize || (h.blocks - 1) * h.blockSize + last != expected)
        fail(tr("%1: its compression header (%2 blocks of %3 bytes) does not fit its size of %4 bytes.")
                 .arg(what)
                 .arg(h.blocks)
                 .arg(h.blockSize)
                 .arg(expected));
    h.length = std::size_t((3 + h.blocks) * hs);
    for (std::uint64_t b = 0; b < h.blocks; ++b) {
        h.compressedSizes.push_back(word(data + (3 + b) * hs, f));
        h.compressedTotal += h.compressedSizes.back();
    }
    h.payload = expected;
    return h;
}

// The decoded array from `data` (header and blocks, raw bytes).
std::vector<unsigned char> decodeBlocks(const unsigned char* data, std::size_t available, const BlockFormat& f, std::uint64_t expected,
                                        const QString& what, JobControl& control) {
    const BlockHeader h = readHeader(data, available, f, expected, what);
    const std::size_t rest = available - h.length;
    checkMemory(std::size_t(expected), what);
    std::vector<unsigned char> out(static_cast<std::size_t>(expected));
    if (!f.compressed) {
        if (rest < expected) fail(tr("%1: truncated: %2 of its %3 bytes are there.").arg(what).arg(rest).arg(expected));
        if (expected) std::memcpy(out.data(), data + h.length, std::size_t(expected));
        return out;
    }
    if (h.compressedTotal > rest) fail(tr("%1: truncated: %2 of its %3 compressed bytes are there.").arg(what).arg(rest).arg(h.compressedTotal));
    const unsigned char* in = data + h.length;
    std::size_t done = 0;
    for (std::uint64_t b = 0; b < h.blocks; ++b) {
        control.throwIfCancelled();
        const std::uint64_t want = b + 1 == h.blocks ? expected - done : h.blockSize;
        uLongf produced = uLongf(want);
        if (uncompress(out.data() + done, &produced, in, uLong(h.compressedSizes[b])) != Z_OK || produced != want)
            fail(tr("%1: compressed block %2 is corrupt.").arg(what).arg(b + 1));
        in += h.compressedSizes[b];
        done += std::size_t(want);
        control.setProgress(double(done) / double(std::max<std::uint64_t>(expected, 1)));
    }
    return out;
}

QByteArray fromBase64(QByteArrayView text) { return QByteArray::fromBase64(QByteArray(text.data(), text.size())); }

QByteArray withoutSpace(QByteArrayView text) {
    QByteArray out;
    out.reserve(text.size());
    for (char c : text)
        if (!std::isspace(static_cast<unsigned char>(c))) out.append(c);
    return out;
}

// Base64 text of a header + data stream. VTK encodes a compressed array's header on its own (it
// ends with its own padding) and then the blocks; an uncompressed array's header either on its
// own or with the data: told apart by the padding where the header's encoding would end.
std::vector<unsigned char> decodeBase64Blocks(QByteArrayView text, const BlockFormat& f, std::uint64_t expected, const QString& what,
                                              JobControl& control) {
    const QByteArray t = withoutSpace(text);
    auto encodedLength = [](std::size_t bytes) { return qsizetype(4 * ((bytes + 2) / 3)); };
    qsizetype headerChars = 0;
    QByteArray header;
    if (f.compressed) {
        const QByteArray first = fromBase64(t.left(encodedLength(f.headerSize)));
        if (std::size_t(first.size()) < f.headerSize) fail(tr("%1: truncated in its compression header.").arg(what));
        const std::uint64_t blocks = word(reinterpret_cast<const unsigned char*>(first.constData()), f);
        if (blocks > std::uint64_t(t.size()))
            fail(tr("%1: its compression header (%2 blocks) does not fit its size of %3 bytes.").arg(what).arg(blocks).arg(expected));
        headerChars = encodedLength(std::size_t((3 + blocks) * f.headerSize));
    } else {
        const qsizetype own = encodedLength(f.headerSize);
        headerChars = t.size() >= own && t.at(own - 1) == '=' ? own : 0;
    }
    QByteArray bytes;
    if (headerChars > 0)
        bytes = fromBase64(t.left(headerChars)) + fromBase64(t.mid(headerChars));
    else
        bytes = fromBase64(t);
    return decodeBlocks(reinterpret_cast<const unsigned char*>(bytes.constData()), std::size_t(bytes.size()), f, expected, what, control);
}

// --- XML ------------------------------------------------------------------------------------

struct ArraySpec {
    QString name;
    VtkType type = VtkType::Float32;
    int components = 1;
    QString format;         // ascii, binary, appended
    qint64 offset = -1;     // appended
    QByteArray inlineText;  // ascii and binary
    PieceMap map;
};

std::vector<double> numbersOf(const QString& text) {
    std::vector<double> out;
    for (const QString& t : text.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double v = t.toDouble(&ok);
        out.push_back(ok ? v : std::nan(""));
    }
    return out;
}

std::optional<std::array<int, 6>> extentOf(const QString& text) {
    const auto n = numbersOf(text);
    if (n.size() != 6) return std::nullopt;
    std::array<int, 6> e{};
    for (int i = 0; i < 6; ++i) {
        if (!std::isfinite(n[std::size_t(i)]) || std::abs(n[std::size_t(i)]) > 1e9) return std::nullopt;
        e[std::size_t(i)] = int(n[std::size_t(i)]);
    }
    for (int a = 0; a < 3; ++a)
        if (e[std::size_t(2 * a + 1)] < e[std::size_t(2 * a)]) return std::nullopt;
    return e;
}

}  // namespace

// What a .vti says before its data: the file's block format, the grid, its geometry and the
// arrays, and where the appended data begins. Throws Failure.
struct VtiHeader {
    BlockFormat format;
    bool littleEndian = true;
    std::array<int, 6> whole{};
    std::vector<double> origin{0, 0, 0}, spacing{1, 1, 1}, direction;
    QString appendedEncoding;
    qint64 appendedStart = -1, appendedEnd = -1;
    std::vector<ArraySpec> arrays;
};

VtiHeader parseVtiHeader(const QByteArray& bytes, const QString& path) {
    // The appended section is not XML (raw bytes after "_"): the XML reader sees only what
    // comes before its content.
    const qsizetype appendedTag = bytes.indexOf("<AppendedData");
    qsizetype xmlEnd = bytes.size(), appendedStart = -1, appendedEnd = -1;
    if (appendedTag >= 0) {
        const qsizetype close = bytes.indexOf('>', appendedTag);
        const qsizetype underscore = close < 0 ? -1 : bytes.indexOf('_', close);
        if (underscore < 0) fail(tr("%1: its AppendedData has no \"_\" before the data.").arg(path));
        xmlEnd = close + 1;
        appendedStart = underscore + 1;
        appendedEnd = bytes.lastIndexOf("</AppendedData>");
        if (appendedEnd < appendedStart) appendedEnd = bytes.size();  // a truncated file: its arrays say what is missing
    }
    QXmlStreamReader xml(bytes.left(xmlEnd));
    BlockFormat format;
    bool sawFile = false, sawImage = false, littleEndian = true;
    std::optional<std::array<int, 6>> whole;
    std::vector<double> origin{0, 0, 0}, spacing{1, 1, 1}, direction;
    std::optional<std::array<int, 6>> piece;
    QString appendedEncoding;
    std::vector<ArraySpec> arrays;
    int depthInPointData = 0;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const auto a = xml.attributes();
            const auto name = xml.name();
            if (name == QLatin1String("VTKFile")) {
                sawFile = true;
                if (a.value("type") != QLatin1String("ImageData"))
                    fail(tr("%1: a VTK XML file of type \"%2\"; image data (.vti) can be opened.").arg(path, a.value("type").toString()));
                littleEndian = a.value("byte_order") != QLatin1String("BigEndian");
                format.swap = littleEndian != (Q_BYTE_ORDER == Q_LITTLE_ENDIAN);
                const auto header = a.value("header_type");
                format.headerSize = header == QLatin1String("UInt64") ? 8 : 4;
                if (!header.isEmpty() && header != QLatin1String("UInt64") && header != QLatin1String("UInt32"))
                    fail(tr("%1: header_type \"%2\" is not UInt32 or UInt64.").arg(path, header.toString()));
                const auto compressor = a.value("compressor");
                format.compressed = !compressor.isEmpty();
                if (format.compressed && compressor != QLatin1String("vtkZLibDataCompressor"))
                    fail(tr("%1: compressed with %2; zlib (vtkZLibDataCompressor) can be read.").arg(path, compressor.toString()));
            } else if (name == QLatin1String("ImageData")) {
                sawImage = true;
                whole = extentOf(a.value("WholeExtent").toString());
                if (!whole) fail(tr("%1: its WholeExtent \"%2\" is not six ordered integers.").arg(path, a.value("WholeExtent").toString()));
                if (a.hasAttribute("Origin")) origin = numbersOf(a.value("Origin").toString());
                if (a.hasAttribute("Spacing")) spacing = numbersOf(a.value("Spacing").toString());
                if (a.hasAttribute("Direction")) direction = numbersOf(a.value("Direction").toString());
            } else if (name == QLatin1String("Piece")) {
                piece = extentOf(a.value("Extent").toString());
                if (!piece || !whole) fail(tr("%1: a Piece's Extent \"%2\" is not six ordered integers.").arg(path, a.value("Extent").toString()));
                for (int k = 0; k < 3; ++k)
                    if ((*piece)[std::size_t(2 * k)] < (*whole)[std::size_t(2 * k)] ||
                        (*piece)[std::size_t(2 * k + 1)] > (*whole)[std::size_t(2 * k + 1)])
                        fail(tr("%1: a Piece's Extent \"%2\" lies outside the WholeExtent.").arg(path, a.value("Extent").toString()));
            } else if (name == QLatin1String("PointData")) {
                ++depthInPointData;
            } else if (name == QLatin1String("DataArray") && depthInPointData > 0 && piece) {
                ArraySpec s;
                s.name = a.value("Name").toString();
                const auto type = xmlType(a.value("type").toString());
                if (!type)
                    fail(tr("%1: array \"%2\" has the type \"%3\" (Int8 to Float64 can be read).").arg(path, s.name, a.value("type").toString()));
                s.type = *type;
                s.components = a.hasAttribute("NumberOfComponents") ? a.value("NumberOfComponents").toInt() : 1;
                if (s.components < 1 || s.components > 16)
                    fail(tr("%1: array \"%2\" has %3 components (1 to 16 can be read).").arg(path, s.name, a.value("NumberOfComponents").toString()));
                s.format = a.value("format").toString();
                if (s.format == QLatin1String("appended")) {
                    bool ok = false;
                    s.offset = a.value("offset").toLongLong(&ok);
                    if (!ok || s.offset < 0) fail(tr("%1: array \"%2\" has no valid offset into the appended data.").arg(path, s.name));
                } else if (s.format == QLatin1String("ascii") || s.format == QLatin1String("binary")) {
                    s.inlineText = xml.readElementText().toLatin1();
                } else {
                    fail(tr("%1: array \"%2\" has the format \"%3\" (ascii, binary or appended).").arg(path, s.name, s.format));
                }
                for (int k = 0; k < 3; ++k) {
                    s.map.offset[std::size_t(k)] = (*piece)[std::size_t(2 * k)] - (*whole)[std::size_t(2 * k)];
                    s.map.size[std::size_t(k)] = (*piece)[std::size_t(2 * k + 1)] - (*piece)[std::size_t(2 * k)] + 1;
                }
                arrays.push_back(std::move(s));
            } else if (name == QLatin1String("AppendedData")) {
                appendedEncoding = a.value("encoding").toString();
                break;
            }
        } else if (xml.isEndElement() && xml.name() == QLatin1String("PointData")) {
            --depthInPointData;
        }
    }
    if (xml.hasError() && xml.error() != QXmlStreamReader::PrematureEndOfDocumentError)
        fail(tr("%1: not a VTK XML file (XML error at line %2: %3).").arg(path).arg(xml.lineNumber()).arg(xml.errorString()));
    if (!sawFile || !sawImage || !whole) fail(tr("%1: not VTK XML image data (no VTKFile of type ImageData).").arg(path));
    if (arrays.empty()) fail(tr("%1: it holds no point data to show.").arg(path));
    return VtiHeader{format, littleEndian, *whole, origin, spacing, direction, appendedEncoding, appendedStart, appendedEnd, std::move(arrays)};
}

std::shared_ptr<Volume> parseVti(const QByteArray& bytes, const QString& path, JobControl& control, QString* error) {
    return guarded(path, error, [&]() -> std::shared_ptr<Volume> {
        VtiHeader h = parseVtiHeader(bytes, path);
        const BlockFormat& format = h.format;
        const std::optional<std::array<int, 6>> whole = h.whole;
        const std::vector<double>&origin = h.origin, &spacing = h.spacing, &direction = h.direction;
        const QString& appendedEncoding = h.appendedEncoding;
        const qint64 appendedStart = h.appendedStart, appendedEnd = h.appendedEnd;
        std::vector<ArraySpec>& arrays = h.arrays;
        const Volume::Dimensions dims{(*whole)[1] - (*whole)[0] + 1, (*whole)[3] - (*whole)[2] + 1, (*whole)[5] - (*whole)[4] + 1};
        std::uint64_t voxels = 0;
        try {
            voxels = Volume::checkedVoxelCount(dims);
        } catch (const VolumeError& e) {
            fail(tr("%1: %2").arg(path, QString::fromUtf8(e.what())));
        }
        // The fields: one per component of each distinct array name, in the order of the first
        // piece; every byte they need is checked against free memory before any is allocated.
        std::vector<const ArraySpec*> firsts;
        for (const ArraySpec& s : arrays)
            if (std::none_of(firsts.begin(), firsts.end(), [&](const ArraySpec* f) { return f->name == s.name; })) firsts.push_back(&s);
        std::size_t total = 0;
        for (const ArraySpec* s : firsts) total += std::size_t(voxels) * scalarSize(storedAs(s->type)) * std::size_t(s->components);
        checkMemory(total, path);
        auto volume = std::make_shared<Volume>(dims);
        std::map<QString, std::vector<ScalarField*>> fieldsOf;
        bool anyNarrowed = false;
        for (const ArraySpec* s : firsts) {
            const QString base = s->name.isEmpty() ? QFileInfo(path).completeBaseName() : s->name;
            for (int c = 0; c < s->components; ++c)
                fieldsOf[s->name].push_back(
                    &volume->addField(s->components == 1 ? base : QStringLiteral("%1[%2]").arg(base).arg(c), storedAs(s->type)));
            anyNarrowed = anyNarrowed || narrowed(s->type);
        }
        for (ArraySpec& s : arrays) {
            control.throwIfCancelled();
            s.map.whole = dims;
            const QString what = tr("%1, array \"%2\"").arg(path, s.name);
            const std::uint64_t expected = std::uint64_t(s.map.tuples()) * std::uint64_t(s.components) * sizeOf(s.type);
            const auto& fields = fieldsOf[s.name];
            if (int(fields.size()) != s.components) fail(tr("%1: its pieces disagree on its number of components.").arg(what));
            if (s.format == QLatin1String("ascii")) {
                const auto values = numbersOf(QString::fromLatin1(s.inlineText));
                if (values.size() != s.map.tuples() * std::size_t(s.components))
                    fail(tr("%1: %2 numbers where its size needs %3.").arg(what).arg(values.size()).arg(s.map.tuples() * std::size_t(s.components)));
                for (std::size_t t = 0; t < s.map.tuples(); ++t)
                    for (int c = 0; c < s.components; ++c)
                        store(*fields[std::size_t(c)], s.map.target(t), values[t * std::size_t(s.components) + std::size_t(c)]);
                continue;
            }
            std::vector<unsigned char> decoded;
            if (s.format == QLatin1String("binary")) {
                decoded = decodeBase64Blocks(QByteArrayView(s.inlineText), format, expected, what, control);
            } else {
                if (appendedStart < 0) fail(tr("%1: it refers to appended data the file does not have.").arg(what));
                const qint64 begin = appendedStart + s.offset;
                if (begin > appendedEnd) fail(tr("%1: its offset %2 lies beyond the appended data.").arg(what).arg(s.offset));
                if (appendedEncoding == QLatin1String("base64")) {
                    decoded = decodeBase64Blocks(QByteArrayView(bytes.constData() + begin, appendedEnd - begin), format, expected, what, control);
                } else if (appendedEncoding == QLatin1String("raw")) {
                    decoded = decodeBlocks(reinterpret_cast<const unsigned char*>(bytes.constData()) + begin, std::size_t(appendedEnd - begin),
                                           format, expected, what, control);
                } else {
                    fail(tr("%1: appended data of encoding \"%2\" (raw or base64).").arg(path, appendedEncoding));
                }
            }
            scatter(decoded.data(), s.type, format.swap, s.components, s.map, fields, control);
        }
        for (int k = 0; k < volume->fieldCount(); ++k) volume->field(k).invalidateStatistics();
        // Origin is where index (0, 0, 0) lies; the grid starts at the WholeExtent's first index.
        if (origin.size() != 3 || spacing.size() != 3 || !std::all_of(origin.begin(), origin.end(), [](double v) { return std::isfinite(v); }))
            fail(tr("%1: its Origin and Spacing must be three numbers each.").arg(path));
        Volume::Matrix3 d{1, 0, 0, 0, 1, 0, 0, 0, 1};
        if (direction.size() == 9 && std::all_of(direction.begin(), direction.end(), [](double v) { return std::isfinite(v); }))
            for (int i = 0; i < 9; ++i) d[std::size_t(i)] = direction[std::size_t(i)];
        try {
            volume->setSpacing({spacing[0], spacing[1], spacing[2]});
            volume->setDirection(d);
        } catch (const VolumeError& e) {
            fail(tr("%1: %2").arg(path, QString::fromUtf8(e.what())));
        }
        Volume::Vector3 o{origin[0], origin[1], origin[2]};
        for (int row = 0; row < 3; ++row)
            for (int axis = 0; axis < 3; ++axis)
                o[std::size_t(row)] += d[std::size_t(row * 3 + axis)] * (*whole)[std::size_t(2 * axis)] * spacing[std::size_t(axis)];
        volume->setOrigin(o);
        if (anyNarrowed) volume->warnings << tr("64-bit data narrowed to float.");
        return volume;
    });
}

namespace {

// The whole file in memory (both formats are parsed from bytes: the fuzz targets' way in too),
// after checking that it fits.
using Parser = std::shared_ptr<Volume> (*)(const QByteArray&, const QString&, JobControl&, QString*);

std::shared_ptr<Volume> readWhole(const QString& path, JobControl& control, QString* error, Parser parse) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = tr("%1: cannot be opened (%2).").arg(path, file.errorString());
        return nullptr;
    }
    try {
        checkMemory(std::size_t(file.size()), path);
    } catch (const MemoryError& e) {
        if (error) *error = e.message;
        return nullptr;
    }
    return parse(file.readAll(), path, control, error);
}

}  // namespace

// A .vti of one scalar array, appended raw and uncompressed, in one piece: streamed into a reduced
// copy (ReducedRead.h) when it does not fit in memory or one is asked for. Anything else is read
// whole (or refused, when a reduction was asked for).
std::shared_ptr<Volume> readReducedVti(const QString& path, Reduction reduce, JobControl& control, QString* error, bool* handled) {
    *handled = false;
    return guarded(path, error, [&]() -> std::shared_ptr<Volume> {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) fail(tr("%1: cannot be opened (%2).").arg(path, file.errorString()));
        // The XML before the appended data: at most 16 MiB of it.
        QByteArray head;
        qsizetype underscore = -1;
        while (head.size() < (16 << 20) && !file.atEnd()) {
            head += file.read(1 << 16);
            const qsizetype tag = head.indexOf("<AppendedData");
            const qsizetype close = tag < 0 ? -1 : head.indexOf('>', tag);
            underscore = close < 0 ? -1 : head.indexOf('_', close);
            if (underscore >= 0) break;
        }
        auto refuse = [&](const QString& what) -> std::shared_ptr<Volume> {
            if (reduce > 1)
                fail(tr("%1: a reduced copy streams one scalar array of 8 to 32-bit values, appended raw and uncompressed; this file has %2.")
                         .arg(path, what));
            return nullptr;
        };
        if (underscore < 0) return refuse(tr("no appended data"));
        const VtiHeader h = parseVtiHeader(head, path);
        const Volume::Dimensions dims{h.whole[1] - h.whole[0] + 1, h.whole[3] - h.whole[2] + 1, h.whole[5] - h.whole[4] + 1};
        if (h.arrays.size() != 1) return refuse(tr("%1 arrays or pieces").arg(h.arrays.size()));
        const ArraySpec& a = h.arrays.front();
        if (a.format != QLatin1String("appended") || h.appendedEncoding != QLatin1String("raw")) return refuse(tr("%1 data").arg(a.format));
        if (h.format.compressed) return refuse(tr("compressed data"));
        if (a.components != 1) return refuse(tr("%1 components").arg(a.components));
        if (narrowed(a.type)) return refuse(tr("64-bit values"));
        for (int k = 0; k < 3; ++k)
            if (a.map.offset[std::size_t(k)] != 0 || a.map.size[std::size_t(k)] != dims[std::size_t(k)])
                return refuse(tr("a piece smaller than the image"));
        const ScalarType type = storedAs(a.type);
        const int factor = reductionFactor(reduce, dims, type, 1);
        if (factor <= 1) return nullptr;
        *handled = true;
        // The array's block: its byte count (UInt32 or UInt64), then the values.
        const qint64 begin = h.appendedStart + a.offset;
        const std::uint64_t expected = Volume::checkedVoxelCount(dims) * sizeOf(a.type);
        if (!file.seek(begin) || file.size() - begin < qint64(h.format.headerSize) + qint64(expected))
            fail(tr("%1: truncated: the file ends before the %2 bytes of array \"%3\".").arg(path).arg(expected).arg(a.name));
        unsigned char count[8] = {};
        file.read(reinterpret_cast<char*>(count), h.format.headerSize);
        if (word(count, h.format) != expected)
            fail(tr("%1: array \"%2\" says it holds %3 bytes; its size needs %4.").arg(path, a.name).arg(word(count, h.format)).arg(expected));
        auto volume = readReduced(file, path, dims, type, !h.littleEndian, false, factor,
                                  a.name.isEmpty() ? QFileInfo(path).completeBaseName() : a.name, control);
        Volume::Matrix3 d{1, 0, 0, 0, 1, 0, 0, 0, 1};
        if (h.direction.size() == 9 && std::all_of(h.direction.begin(), h.direction.end(), [](double v) { return std::isfinite(v); }))
            for (int i = 0; i < 9; ++i) d[std::size_t(i)] = h.direction[std::size_t(i)];
        if (h.origin.size() != 3 || h.spacing.size() != 3) fail(tr("%1: its Origin and Spacing must be three numbers each.").arg(path));
        try {
            volume->setSpacing({h.spacing[0], h.spacing[1], h.spacing[2]});
            volume->setDirection(d);
        } catch (const VolumeError& e) {
            fail(tr("%1: %2").arg(path, QString::fromUtf8(e.what())));
        }
        Volume::Vector3 o{h.origin[0], h.origin[1], h.origin[2]};
        for (int row = 0; row < 3; ++row)
            for (int axis = 0; axis < 3; ++axis)
                o[std::size_t(row)] += d[std::size_t(row * 3 + axis)] * h.whole[std::size_t(2 * axis)] * h.spacing[std::size_t(axis)];
        volume->setOrigin(o);
        describeReduction(*volume, dims, factor, path);
        volume->description = QFileInfo(path).fileName();
        return volume;
    });
}

std::shared_ptr<Volume> readVti(const QString& path, JobControl& control, QString* error, int reduce) {
    if (reduce != 1) {
        bool handled = false;
        QString why;
        auto reduced = readReducedVti(path, reduce, control, &why, &handled);
        if (reduced) return reduced;
        if (handled || (reduce > 1 && !why.isEmpty())) {
            if (error) *error = why;
            return nullptr;
        }
    }
    return readWhole(path, control, error, parseVti);
}

// --- Legacy .vtk ----------------------------------------------------------------------------

std::shared_ptr<Volume> parseLegacyVtk(const QByteArray& bytes, const QString& path, JobControl& control, QString* error) {
    return guarded(path, error, [&]() -> std::shared_ptr<Volume> {
        qsizetype pos = 0;
        auto line = [&]() -> QString {
            if (pos >= bytes.size()) fail(tr("%1: the file ends inside its header.").arg(path));
            qsizetype end = bytes.indexOf('\n', pos);
            if (end < 0) end = bytes.size();
            QString l = QString::fromLatin1(bytes.constData() + pos, end - pos).trimmed();
            pos = end + 1;
            return l;
        };
        auto nextLine = [&]() -> QString {  // skipping blank lines
            for (;;) {
                QString l = line();
                if (!l.isEmpty()) return l;
            }
        };
        if (!line().startsWith(QLatin1String("# vtk DataFile"))) fail(tr("%1: not a legacy VTK file (no \"# vtk DataFile\" line).").arg(path));
        line();  // title
        const QString mode = nextLine().toUpper();
        if (mode != QLatin1String("ASCII") && mode != QLatin1String("BINARY")) fail(tr("%1: neither ASCII nor BINARY (\"%2\").").arg(path, mode));
        const bool binary = mode == QLatin1String("BINARY");
        const QString dataset = nextLine();
        if (dataset.simplified().toUpper() != QLatin1String("DATASET STRUCTURED_POINTS"))
            fail(tr("%1: a legacy VTK \"%2\"; STRUCTURED_POINTS can be opened.").arg(path, dataset));
        std::vector<double> dims, spacing{1, 1, 1}, origin{0, 0, 0};
        qint64 points = -1;
        while (points < 0) {
            const QStringList t = nextLine().split(QLatin1Char(' '), Qt::SkipEmptyParts);
            const QString key = t.value(0).toUpper();
            const auto rest = numbersOf(t.mid(1).join(QLatin1Char(' ')));
            if (key == QLatin1String("DIMENSIONS"))
                dims = rest;
            else if (key == QLatin1String("SPACING") || key == QLatin1String("ASPECT_RATIO"))
                spacing = rest;
            else if (key == QLatin1String("ORIGIN"))
                origin = rest;
            else if (key == QLatin1String("POINT_DATA") && rest.size() == 1 && rest[0] >= 0 && rest[0] < 1e15)
                points = qint64(rest[0]);
            else if (key == QLatin1String("CELL_DATA"))
                fail(tr("%1: it holds cell data only; point data can be opened.").arg(path));
        }
        if (dims.size() != 3 || !std::all_of(dims.begin(), dims.end(), [](double v) { return v >= 1 && v < 1e9; }))
            fail(tr("%1: its DIMENSIONS are not three positive integers.").arg(path));
        const Volume::Dimensions d{int(dims[0]), int(dims[1]), int(dims[2])};
        std::uint64_t voxels = 0;
        try {
            voxels = Volume::checkedVoxelCount(d);
        } catch (const VolumeError& e) {
            fail(tr("%1: %2").arg(path, QString::fromUtf8(e.what())));
        }
        if (std::uint64_t(points) != voxels) fail(tr("%1: POINT_DATA %2 where DIMENSIONS give %3 points.").arg(path).arg(points).arg(voxels));
        auto volume = std::make_shared<Volume>(d);
        PieceMap map;
        map.size = {d[0], d[1], d[2]};
        map.whole = d;
        bool anyNarrowed = false;
        // One array: its values (binary: big-endian, right after its header line; ASCII: numbers).
        auto readArray = [&](const QString& name, int components, VtkType type) {
            if (components < 1 || components > 16)
                fail(tr("%1: array \"%2\" has %3 components (1 to 16 can be read).").arg(path, name).arg(components));
            const std::size_t count = std::size_t(voxels) * std::size_t(components);
            checkMemory(count * std::max(sizeOf(type), scalarSize(storedAs(type))), path);
            std::vector<ScalarField*> fields;
            for (int c = 0; c < components; ++c)
                fields.push_back(&volume->addField(components == 1 ? name : QStringLiteral("%1[%2]").arg(name).arg(c), storedAs(type)));
            anyNarrowed = anyNarrowed || narrowed(type);
            if (binary) {
                const std::size_t need = count * sizeOf(type);
                if (std::uint64_t(bytes.size() - pos) < need)
                    fail(tr("%1, array \"%2\": truncated: %3 of its %4 bytes are there.").arg(path, name).arg(bytes.size() - pos).arg(need));
                scatter(reinterpret_cast<const unsigned char*>(bytes.constData()) + pos, type, Q_BYTE_ORDER == Q_LITTLE_ENDIAN, components, map,
                        fields, control);
                pos += qsizetype(need);
                return;
            }
            std::size_t read = 0;
            while (read < count) {
                if (pos >= bytes.size()) fail(tr("%1, array \"%2\": %3 numbers where its size needs %4.").arg(path, name).arg(read).arg(count));
                for (double v : numbersOf(line())) {
                    if (read >= count) break;
                    store(*fields[read % std::size_t(components)], read / std::size_t(components), v);
                    ++read;
                }
                if ((read & 0xffff) == 0) control.throwIfCancelled();
            }
        };
        while (pos < bytes.size()) {
            const QString header = line();
            if (header.isEmpty()) continue;
            const QStringList t = header.split(QLatin1Char(' '), Qt::SkipEmptyParts);
            const QString key = t.value(0).toUpper();
            if (key == QLatin1String("SCALARS")) {
                const auto type = legacyType(t.value(2));
                if (!type) fail(tr("%1: SCALARS \"%2\" of type \"%3\" cannot be read.").arg(path, t.value(1), t.value(2)));
                const int components = t.size() > 3 ? t.value(3).toInt() : 1;
                // LOOKUP_TABLE follows (optional in files other tools write).
                const qsizetype before = pos;
                if (!line().toUpper().startsWith(QLatin1String("LOOKUP_TABLE"))) pos = before;
                readArray(t.value(1), components, *type);
            } else if (key == QLatin1String("FIELD")) {
                const int arrays = t.value(2).toInt();
                for (int k = 0; k < arrays; ++k) {
                    const QStringList a = nextLine().split(QLatin1Char(' '), Qt::SkipEmptyParts);
                    const auto type = legacyType(a.value(3));
                    if (a.size() < 4 || !type)
                        fail(tr("%1: FIELD array line \"%2\" is not NAME COMPONENTS TUPLES TYPE.").arg(path, a.join(QLatin1Char(' '))));
                    if (a.value(2).toLongLong() != qint64(voxels))
                        fail(tr("%1, array \"%2\": %3 tuples where the grid has %4 points.").arg(path, a.value(0), a.value(2)).arg(voxels));
                    readArray(a.value(0), a.value(1).toInt(), *type);
                }
            } else if (key == QLatin1String("METADATA")) {
                // Information keys for the arrays above: up to the next blank line.
                while (pos < bytes.size() && !line().isEmpty()) {}
            } else if (key == QLatin1String("CELL_DATA")) {
                break;  // cell arrays are not point data
            } else if (key == QLatin1String("VECTORS") || key == QLatin1String("NORMALS")) {
                const auto type = legacyType(t.value(2));
                if (!type) fail(tr("%1: %2 \"%3\" of type \"%4\" cannot be read.").arg(path, key, t.value(1), t.value(2)));
                readArray(t.value(1), 3, *type);
            } else {
                fail(tr("%1: unexpected \"%2\" in its point data.").arg(path, header.left(40)));
            }
        }
        if (volume->fieldCount() == 0) fail(tr("%1: it holds no point data to show.").arg(path));
        for (int k = 0; k < volume->fieldCount(); ++k) volume->field(k).invalidateStatistics();
        if (spacing.size() != 3 || origin.size() != 3) fail(tr("%1: its SPACING and ORIGIN must be three numbers each.").arg(path));
        try {
            volume->setSpacing({spacing[0], spacing[1], spacing[2]});
        } catch (const VolumeError& e) {
            fail(tr("%1: %2").arg(path, QString::fromUtf8(e.what())));
        }
        volume->setOrigin({origin[0], origin[1], origin[2]});
        if (anyNarrowed) volume->warnings << tr("64-bit data narrowed to float.");
        return volume;
    });
}

std::shared_ptr<Volume> readLegacyVtk(const QString& path, JobControl& control, QString* error) {
    return readWhole(path, control, error, parseLegacyVtk);
}

// --- Writing .vti ---------------------------------------------------------------------------

bool writeVti(const Volume& volume, const QString& path, QString* error) {
    static const char* const typeNames[] = {"UInt8", "Int8", "UInt16", "Int16", "UInt32", "Int32", "Float32"};
    // Each field: UInt64 header [blocks, block size, last block size, compressed sizes] + blocks.
    constexpr std::size_t kBlock = std::size_t(1) << 20;
    std::vector<QByteArray> payloads;
    for (int f = 0; f < volume.fieldCount(); ++f) {
        const ScalarField& field = volume.field(f);
        const auto* data = static_cast<const Bytef*>(field.data());
        const std::size_t size = field.byteSize();
        const std::size_t blocks = std::max<std::size_t>(1, (size + kBlock - 1) / kBlock);
        std::vector<std::uint64_t> header{blocks, kBlock, size % kBlock};
        QByteArray body;
        for (std::size_t b = 0; b < blocks; ++b) {
            const std::size_t n = std::min(kBlock, size - b * kBlock);
            uLongf room = compressBound(uLong(n));
            QByteArray out(qsizetype(room), Qt::Uninitialized);
            if (compress2(reinterpret_cast<Bytef*>(out.data()), &room, data + b * kBlock, uLong(n), 6) != Z_OK) {
                if (error) *error = tr("%1: compression failed.").arg(path);
                return false;
            }
            out.truncate(qsizetype(room));
            header.push_back(std::uint64_t(room));
            body += out;
        }
        QByteArray payload(reinterpret_cast<const char*>(header.data()), qsizetype(header.size() * sizeof(std::uint64_t)));
        payloads.push_back(payload + body);
    }
    const auto& d = volume.dimensions();
    const auto& s = volume.spacing();
    const auto& o = volume.origin();
    const auto& m = volume.direction();
    auto num = [](double v) { return QString::number(v, 'g', 17); };
    QString xml;
    xml += QStringLiteral(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" "
        "compressor=\"vtkZLibDataCompressor\">\n");
    xml += QStringLiteral("  <ImageData WholeExtent=\"0 %1 0 %2 0 %3\" Origin=\"%4 %5 %6\" Spacing=\"%7 %8 %9\" Direction=\"")
               .arg(d[0] - 1)
               .arg(d[1] - 1)
               .arg(d[2] - 1)
               .arg(num(o[0]), num(o[1]), num(o[2]), num(s[0]), num(s[1]), num(s[2]));
    for (int i = 0; i < 9; ++i) xml += (i ? QStringLiteral(" ") : QString()) + num(m[std::size_t(i)]);
    xml += QStringLiteral("\">\n    <Piece Extent=\"0 %1 0 %2 0 %3\">\n      <PointData>\n").arg(d[0] - 1).arg(d[1] - 1).arg(d[2] - 1);
    qint64 offset = 0;
    for (int f = 0; f < volume.fieldCount(); ++f) {
        const ScalarField& field = volume.field(f);
        const QString name = field.name().isEmpty() ? QStringLiteral("field%1").arg(f) : field.name().toHtmlEscaped();
        xml += QStringLiteral("        <DataArray type=\"%1\" Name=\"%2\" format=\"appended\" offset=\"%3\"/>\n")
                   .arg(QLatin1String(typeNames[int(field.type())]), name)
                   .arg(offset);
        offset += payloads[std::size_t(f)].size();
    }
    xml += QStringLiteral("      </PointData>\n    </Piece>\n  </ImageData>\n  <AppendedData encoding=\"raw\">\n   _");
    static_assert(Q_BYTE_ORDER == Q_LITTLE_ENDIAN, "the writer assumes a little-endian host");
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    bool ok = file.write(xml.toUtf8()) >= 0;
    for (const QByteArray& p : payloads) ok = ok && file.write(p) == p.size();
    ok = ok && file.write("\n  </AppendedData>\n</VTKFile>\n") >= 0;
    if (!ok || !file.commit()) {
        if (error) *error = tr("%1: cannot be written (%2).").arg(path, file.errorString());
        return false;
    }
    return true;
}

}  // namespace tfd::io
