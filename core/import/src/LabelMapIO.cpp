#include "tfd/LabelMapIO.h"

#include "DicomSegmentation.h"

#include "tfd/VolumeIO.h"

#include <QFile>
#include <QFileInfo>
#include <QMap>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <map>

namespace tfd::labels {

namespace {

// The key:=value pairs of a NRRD header (the text before the first blank line), as Slicer writes
// its segments there.
QMap<QString, QString> nrrdKeyValues(const QString& path) {
    QMap<QString, QString> pairs;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return pairs;
    if (!file.readLine(16).startsWith("NRRD")) return pairs;
    for (int lines = 0; lines < 100000 && !file.atEnd(); ++lines) {
        const QString line = QString::fromUtf8(file.readLine(1 << 16)).trimmed();
        if (line.isEmpty()) break;
        const qsizetype at = line.indexOf(QLatin1String(":="));
        if (at > 0) pairs.insert(line.left(at), line.mid(at + 2));
    }
    return pairs;
}

struct HeaderSegment {
    Segment segment;
    int layer = 0;
    int fileValue = 0;
};

std::vector<HeaderSegment> slicerSegments(const QMap<QString, QString>& keys) {
    std::vector<HeaderSegment> out;
    for (int i = 0; keys.contains(QStringLiteral("Segment%1_LabelValue").arg(i)) || keys.contains(QStringLiteral("Segment%1_Name").arg(i)); ++i) {
        auto key = [&](const char* what) { return keys.value(QStringLiteral("Segment%1_%2").arg(i).arg(QLatin1String(what))); };
        HeaderSegment s;
        s.fileValue = key("LabelValue").isEmpty() ? i + 1 : key("LabelValue").toInt();
        s.layer = key("Layer").toInt();
        s.segment.name = key("Name").isEmpty() ? QStringLiteral("Segment %1").arg(i + 1) : key("Name");
        const QStringList rgb = key("Color").split(QLatin1Char(' '), Qt::SkipEmptyParts);
        s.segment.colour = rgb.size() == 3 ? QColor::fromRgbF(std::clamp(rgb[0].toFloat(), 0.f, 1.f), std::clamp(rgb[1].toFloat(), 0.f, 1.f),
                                                              std::clamp(rgb[2].toFloat(), 0.f, 1.f))
                                           : defaultColour(i);
        out.push_back(s);
    }
    return out;
}

// Index of the label grid's voxel nearest to each image voxel (or none): the image's grid
// mapped through both volumes' geometry. Same dimensions: the same grid.
class GridMap {
public:
    GridMap(const Volume& image, const Volume& labels) : m_labels(labels) {
        m_same = image.dimensions() == labels.dimensions();
        // world = origin + D * (index * spacing); D orthonormal: index = D^T (world - origin) / spacing.
        const auto& di = image.direction();
        const auto& dl = labels.direction();
        const auto& si = image.spacing();
        const auto& sl = labels.spacing();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                double m = 0.0;  // (D_l^T D_i)[r][c]
                for (int k = 0; k < 3; ++k) m += dl[std::size_t(k * 3 + r)] * di[std::size_t(k * 3 + c)];
                m_matrix[std::size_t(r * 3 + c)] = m * si[std::size_t(c)] / sl[std::size_t(r)];
            }
        for (int r = 0; r < 3; ++r) {
            double o = 0.0;
            for (int k = 0; k < 3; ++k) o += dl[std::size_t(k * 3 + r)] * (image.origin()[std::size_t(k)] - labels.origin()[std::size_t(k)]);
            m_offset[std::size_t(r)] = o / sl[std::size_t(r)];
        }
    }
    bool same() const { return m_same; }
    // The label voxel for image voxel (x, y, z), or -1 outside the label grid.
    std::ptrdiff_t at(int x, int y, int z) const {
        const auto& d = m_labels.dimensions();
        int idx[3];
        for (int r = 0; r < 3; ++r) {
            const double v = m_offset[std::size_t(r)] + m_matrix[std::size_t(r * 3)] * x + m_matrix[std::size_t(r * 3 + 1)] * y +
                             m_matrix[std::size_t(r * 3 + 2)] * z;
            idx[r] = int(std::lround(v));
            if (idx[r] < 0 || idx[r] >= d[std::size_t(r)]) return -1;
        }
        return std::ptrdiff_t(m_labels.index(idx[0], idx[1], idx[2]));
    }

private:
    const Volume& m_labels;
    bool m_same = false;
    std::array<double, 9> m_matrix{};
    std::array<double, 3> m_offset{};
};

QString gridText(const Volume& v) {
    const auto& d = v.dimensions();
    const auto& s = v.spacing();
    return QStringLiteral("%1 x %2 x %3 voxels of %4 x %5 x %6 mm").arg(d[0]).arg(d[1]).arg(d[2]).arg(s[0]).arg(s[1]).arg(s[2]);
}

}  // namespace

std::shared_ptr<DerivedField> LabelMapIO::read(const QString& path, const Volume& image, JobControl& control, QString* error) {
    auto fail = [&](const QString& why) {
        if (error) *error = tr("The label map %1 %2").arg(QFileInfo(path).fileName(), why);
        return nullptr;
    };
    if (!QFileInfo(path).isFile()) return fail(tr("does not exist."));
    if (detail::isDicomFile(path)) return detail::readDicomSegmentation(path, image, error);
    QString why;
    const std::shared_ptr<Volume> file = VolumeIO::open(path, control, &why);
    if (!file) {
        if (error) *error = why;
        return nullptr;
    }
    if (file->reducedBy > 1) return fail(tr("is too large to read whole into the free memory."));
    const bool nrrd = path.endsWith(QLatin1String(".nrrd"), Qt::CaseInsensitive) || path.endsWith(QLatin1String(".nhdr"), Qt::CaseInsensitive);
    const std::vector<HeaderSegment> header = nrrd ? slicerSegments(nrrdKeyValues(path)) : std::vector<HeaderSegment>{};
    const bool layered = std::any_of(header.begin(), header.end(), [](const HeaderSegment& s) { return s.layer != 0; });
    // (layer, value in the file) -> label value: the file's own, or one per segment when layers overlap.
    std::map<std::pair<int, int>, int> valueOf;
    for (std::size_t i = 0; i < header.size(); ++i) valueOf[{header[i].layer, header[i].fileValue}] = layered ? int(i) + 1 : header[i].fileValue;

    // Each voxel's label on the file's grid.
    const std::size_t n = file->voxelCount();
    std::vector<std::uint16_t> own(n, 0);
    bool fractional = false;
    for (int layer = 0; layer < file->fieldCount(); ++layer) {
        const ScalarField& field = file->field(layer);
        // A float volume of fractions is a probability or a fractional segmentation.
        if (field.type() == ScalarType::Float32 && file->fieldCount() == 1) {
            const float* v = field.as<float>();
            bool integral = true, unit = true;
            for (std::size_t i = 0; i < n && (integral || unit); ++i) {
                if (!std::isfinite(v[i])) continue;
                integral = integral && v[i] == std::floor(v[i]);
                unit = unit && v[i] >= 0.f && v[i] <= 1.f;
            }
            if (!integral && !unit) return fail(tr("holds fractional values beyond [0, 1]: labels are integers."));
            fractional = !integral;
        }
        std::ptrdiff_t bad = -1;
        double badValue = 0.0;
        visitTyped(field, [&](const auto* data) {
            for (std::size_t i = 0; i < n; ++i) {
                const double v = double(data[i]);
                if (!std::isfinite(v)) continue;  // NaN: no label
                if (fractional) {
                    if (v > 0.5) own[i] = 1;
                    continue;
                }
                if (v < 0.0 || v > 65535.0) {
                    bad = std::ptrdiff_t(i);
                    badValue = v;
                    return;
                }
                const int value = int(v);
                if (value == 0) continue;
                const auto it = valueOf.find({layer, value});
                own[i] = std::uint16_t(it != valueOf.end() ? it->second : (layered ? 0 : value));
            }
        });
        if (bad >= 0) return fail(tr("holds the label %1 at voxel %2: labels are 0 to 65535.").arg(badValue).arg(bad));
        if (control.isCancelled()) return fail(tr("was not read: cancelled."));
    }

    // On the image's grid.
    std::vector<std::uint16_t> values;
    const GridMap map(image, *file);
    if (map.same()) {
        values = std::move(own);
    } else {
        const auto& d = image.dimensions();
        values.assign(image.voxelCount(), 0);
        std::size_t inside = 0;
        for (int z = 0; z < d[2]; ++z)
            for (int y = 0; y < d[1]; ++y)
                for (int x = 0; x < d[0]; ++x) {
                    const std::ptrdiff_t at = map.at(x, y, z);
                    if (at < 0) continue;
                    ++inside;
                    values[image.index(x, y, z)] = own[std::size_t(at)];
                }
        if (inside == 0) return fail(tr("does not overlap the image (labels: %1; image: %2).").arg(gridText(*file), gridText(image)));
    }

    // The segments: the header's, else one per value present.
    std::vector<Segment> segments;
    if (fractional) {
        segments.push_back({1, QFileInfo(path).completeBaseName(), defaultColour(0)});
    } else if (!header.empty()) {
        for (std::size_t i = 0; i < header.size(); ++i)
            segments.push_back({layered ? int(i) + 1 : header[i].fileValue, header[i].segment.name, header[i].segment.colour});
    } else {
        std::vector<bool> present(65536, false);
        for (std::uint16_t v : values) present[v] = true;
        int k = 0;
        for (int v = 1; v < 65536; ++v)
            if (present[std::size_t(v)]) segments.push_back({v, tr("Label %1").arg(v), defaultColour(k++)});
    }
    return makeLabelField(image.dimensions(), values, segments, path);
}

bool LabelMapIO::writeProbability(const DerivedField& probability, const Volume& image, const QString& name, const QColor& colour,
                                  const QString& path, QString* error) {
    if (!path.endsWith(QLatin1String(".dcm"), Qt::CaseInsensitive)) {
        if (error) *error = tr("%1: a probability is written as a fractional DICOM Segmentation, a .dcm file.").arg(QFileInfo(path).fileName());
        return false;
    }
    if (probability.dimensions() != image.dimensions()) {
        if (error) *error = tr("The probability is not on the image's grid: %1 was not written.").arg(QFileInfo(path).fileName());
        return false;
    }
    return detail::writeFractionalDicomSegmentation(probability, image, name, colour, path, error);
}

bool LabelMapIO::write(const DerivedField& labels, const Volume& image, const QString& path, QString* error) {
    if (labels.dimensions() != image.dimensions()) {
        if (error) *error = tr("The label map is not on the image's grid: %1 was not written.").arg(QFileInfo(path).fileName());
        return false;
    }
    if (path.endsWith(QLatin1String(".dcm"), Qt::CaseInsensitive)) return detail::writeDicomSegmentation(labels, image, path, error);
    Volume out(image.dimensions());
    out.setSpacing(image.spacing());
    out.setOrigin(image.origin());
    out.setDirection(image.direction());
    ScalarField& field = out.addField(QStringLiteral("labels"), ScalarType::UInt16);
    std::copy(labels.words(), labels.words() + labels.voxelCount(), field.as<std::uint16_t>());
    if (!VolumeIO::write(out, path, error)) return false;
    if (!path.endsWith(QLatin1String(".nrrd"), Qt::CaseInsensitive)) return true;  // the keys are NRRD's
    // Slicer's segment keys, in the header before its blank line.
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error) *error = tr("%1 could not be read back to add its segments: %2").arg(path, file.errorString());
        return false;
    }
    QByteArray bytes = file.readAll();
    file.close();
    const qsizetype end = bytes.indexOf("\n\n");
    if (end < 0) {
        if (error) *error = tr("%1 has no NRRD header end.").arg(path);
        return false;
    }
    QByteArray keys;
    const std::vector<Segment> segments = segmentsOf(labels);
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const Segment& s = segments[i];
        const QByteArray prefix = "Segment" + QByteArray::number(qulonglong(i)) + "_";
        keys += prefix + "Color:=" + QByteArray::number(s.colour.redF(), 'g', 6) + " " + QByteArray::number(s.colour.greenF(), 'g', 6) + " " +
                QByteArray::number(s.colour.blueF(), 'g', 6) + "\n";
        keys += prefix + "ID:=Segment_" + QByteArray::number(s.value) + "\n";
        keys += prefix + "LabelValue:=" + QByteArray::number(s.value) + "\n";
        keys += prefix + "Layer:=0\n";
        keys += prefix + "Name:=" + s.name.toUtf8().replace('\n', ' ') + "\n";
    }
    keys += "Segmentation_ContainedRepresentationNames:=Binary labelmap|\nSegmentation_MasterRepresentation:=Binary labelmap\n";
    bytes.insert(end + 1, keys);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(bytes) != bytes.size()) {
        if (error) *error = tr("%1 could not be written: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

}  // namespace tfd::labels
