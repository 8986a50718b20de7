// tfdesigner-cli info / convert: what a path holds (every DICOM series, every skipped file) and
// writing one volume to NRRD, MetaImage or NIfTI with its full geometry.

#include "ImportCommands.h"
#include "CliOutput.h"

#include "render/GlVolumeRenderer.h"

#include "tfd/DicomImport.h"
#include "tfd/MemoryAccount.h"
#include "tfd/VolumeIO.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <cmath>

namespace cli {

namespace {

QJsonArray array3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
QJsonArray array9(const std::array<double, 9>& a) {
    QJsonArray out;
    for (double v : a) out.append(v);
    return out;
}
QJsonValue finiteOrNull(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

struct VolumeFacts {
    QJsonObject json;
    QStringList lines;
};

VolumeFacts describe(const tfd::Volume& v, int index, const QString& modality, int files, QStringList warnings) {
    const auto& d = v.dimensions();
    const auto& f = v.primary();
    const auto range = f.range();
    QJsonArray fields;
    for (int i = 0; i < v.fieldCount(); ++i)
        fields.append(QJsonObject{{"name", v.field(i).name()},
                                  {"type", tfd::scalarTypeName(v.field(i).type())},
                                  {"range", QJsonArray{v.field(i).range().min, v.field(i).range().max}}});
    QJsonArray windows;
    for (const auto& w : v.windows) windows.append(QJsonObject{{"centre", w.centre}, {"width", w.width}, {"name", w.name}});
    for (const QString& w : v.warnings)
        if (!warnings.contains(w)) warnings << w;
    VolumeFacts facts;
    facts.json = QJsonObject{{"index", index},
                             {"description", v.description},
                             {"modality", modality},
                             {"files", files},
                             {"dimensions", QJsonArray{d[0], d[1], d[2]}},
                             {"spacing", array3(v.spacing())},
                             {"origin", array3(v.origin())},
                             {"direction", array9(v.direction())},
                             {"type", tfd::scalarTypeName(f.type())},
                             {"range", QJsonArray{finiteOrNull(range.min), finiteOrNull(range.max)}},
                             {"fields", fields},
                             {"windows", windows},
                             {"warnings", QJsonArray::fromStringList(warnings)}};
    const auto& s = v.spacing();
    const auto& o = v.origin();
    const auto& m = v.direction();
    facts.lines << text("Series %1: %2").arg(index).arg(v.description) << text("  Modality:    %1").arg(modality)
                << text("  Files:       %1").arg(files)
                << text("  Dimensions:  %1 x %2 x %3 (%4 voxels)").arg(d[0]).arg(d[1]).arg(d[2]).arg(v.voxelCount())
                << text("  Type:        %1").arg(tfd::scalarTypeName(f.type())) << text("  Spacing:     %1 x %2 x %3").arg(s[0]).arg(s[1]).arg(s[2])
                << text("  Origin:      %1, %2, %3").arg(o[0]).arg(o[1]).arg(o[2])
                << text("  Direction:   (%1, %2, %3) (%4, %5, %6) (%7, %8, %9)")
                       .arg(m[0])
                       .arg(m[3])
                       .arg(m[6])
                       .arg(m[1])
                       .arg(m[4])
                       .arg(m[7])
                       .arg(m[2])
                       .arg(m[5])
                       .arg(m[8])
                << text("  Value range: %1 .. %2").arg(range.min).arg(range.max) << text("  Fields:      %1").arg(v.fieldCount());
    for (const QString& w : warnings) facts.lines << text("  Warning:     %1").arg(w);
    return facts;
}

// What the importer did to a series (resampled, sheared, grid grown, split and why, ...) and its
// volumes: for the user and for scripts.
void addSeriesFacts(VolumeFacts& facts, const tfd::dicom::Series& s) {
    QJsonArray corrections;
    for (const auto& c : s.corrections) {
        corrections.append(QJsonObject{{"kind", c.kind}, {"detail", c.detail}});
        facts.lines << text("  Correction:  %1: %2").arg(c.kind, c.detail);
    }
    QJsonArray volumes;
    for (const auto& v : s.volumes) volumes.append(v.name);
    if (!s.volumes.empty()) facts.lines << text("  Volumes:     %1").arg(s.volumes.size());
    facts.json["corrections"] = corrections;
    facts.json["volumes"] = volumes;
    facts.json["splitReason"] = s.splitReason;
    facts.json["seriesNumber"] = s.seriesNumber;
    facts.json["seriesInstanceUID"] = s.seriesUid;
}

bool isDicomInput(const QString& path) {
    const QFileInfo info(path);
    if (!info.exists()) return false;
    if (info.isDir()) return true;
    const QString name = info.fileName().toLower();
    for (const char* s : {".nrrd", ".nhdr", ".mha", ".mhd", ".nii", ".nii.gz", ".hdr", ".raw", ".vti", ".vtk"})
        if (name.endsWith(QLatin1String(s))) return false;
    return tfd::dicom::Importer::canOpen(path);
}

}  // namespace

QString sourceFrom(const QStringList& paths, const QString& series, const QString& raw, QString* error) {
    if (paths.isEmpty()) return tfd::VolumeIO::sampleSource();
    if (!raw.isEmpty()) {
        // WxHxD:TYPE[:ENDIAN[:SKIP[:SXxSYxSZ]]]
        const QStringList parts = raw.split(QLatin1Char(':'));
        QStringList full = {parts.value(0), parts.value(1), parts.value(2, QStringLiteral("little")), parts.value(3, QStringLiteral("0")),
                            parts.value(4, QStringLiteral("1x1x1"))};
        QString source = QStringLiteral("raw:") + full.join(QLatin1Char(':')) + QLatin1Char(':') + paths.front();
        if (!tfd::RawParameters::fromSource(source, nullptr)) {
            *error = text("--raw must be WxHxD:TYPE[:little|big[:HEADERBYTES[:SXxSYxSZ]]], e.g. 256x256x128:uint16:big:0:1x1x2.");
            return {};
        }
        return source;
    }
    if (!series.isEmpty()) {
        bool ok = false;
        const int n = series.toInt(&ok);
        if (!ok || n < 0) {
            *error = text("--series must be a series index as `info` prints it (0, 1, ...).");
            return {};
        }
        return tfd::VolumeIO::dicomSeriesSource(paths.front(), n);
    }
    if (paths.size() > 1) return tfd::VolumeIO::fieldsSource(paths);
    return paths.front();
}

// info --memory: what the open volume holds now, and what the view's renderer will add for it on
// a hardware GPU and under a software rasteriser (GlVolumeRenderer's own choices).
void addMemory(VolumeFacts& facts, const tfd::Volume& volume) {
    tfd::MemoryAccount held;
    held.addVolume(volume);
    QJsonObject json = held.toJson();
    facts.lines << text("Memory held (%1 B a voxel):").arg(double(held.total()) / double(volume.voxelCount()), 0, 'f', 2) << held.toLines();
    for (const bool software : {false, true}) {
        tfd::MemoryAccount view;
        for (const auto& use : tfd::gl::GlVolumeRenderer::plannedTextures(volume, software)) view.add(use.what, use.bytes, use.texture);
        const QString where = software ? text("softwareRasteriser") : text("hardwareGpu");
        QJsonObject planned = view.toJson();
        planned.remove(QStringLiteral("residentBytes"));
        planned.remove(QStringLiteral("peakResidentBytes"));
        json[where] = planned;
        facts.lines << (software ? text("The 3D view adds, under a software rasteriser (process memory):")
                                 : text("The 3D view adds, on a hardware GPU:"));
        for (const auto& item : view.items()) facts.lines << text("  %1 MiB  %2").arg(double(item.bytes) / 1048576.0, 8, 'f', 1).arg(item.what);
    }
    facts.json["memory"] = json;
}

int commandInfo(const QStringList& paths, const QString& series, const QString& raw, bool json, bool memory) {
    QString error;
    const QString source = sourceFrom(paths, series, raw, &error);
    if (source.isEmpty()) {
        err() << error << Qt::endl;
        return 2;
    }
    QJsonArray seriesList, skippedList;
    QStringList lines;
    int status = 0;
    if (paths.size() == 1 && series.isEmpty() && raw.isEmpty() && isDicomInput(paths.front())) {
        StderrProgress scanProgress(text("scanning %1").arg(paths.front()));
        const auto scan = tfd::dicom::Importer::scan(paths.front(), scanProgress);
        for (const QString& note : scan.notes) lines << text("Note: %1").arg(note);
        for (int i = 0; i < int(scan.series.size()); ++i) {
            const auto& s = scan.series[std::size_t(i)];
            std::shared_ptr<tfd::Volume> volume;
            QString loadError;
            if (s.refusal.isEmpty()) {
                StderrProgress loadProgress(text("reading series %1").arg(i));
                volume = tfd::dicom::Importer::load(s, loadProgress, &loadError);
            } else {
                loadError = s.refusal;
            }
            if (volume) {
                VolumeFacts facts = describe(*volume, i, s.modality, s.fileCount(), s.warnings);
                addSeriesFacts(facts, s);
                if (memory) addMemory(facts, *volume);
                facts.json["patient"] = s.patientName;
                facts.json["studyDescription"] = s.studyDescription;
                facts.json["studyDate"] = s.studyDate;
                if (s.seriesDescription.isEmpty()) facts.json["description"] = text("Series %1").arg(s.seriesNumber);
                seriesList.append(facts.json);
                lines << facts.lines;
                continue;
            }
            // A series that cannot be opened is still listed, with why.
            QStringList warnings = s.warnings;
            if (!warnings.contains(loadError)) warnings << loadError;
            VolumeFacts facts;
            facts.json = QJsonObject{{"index", i},
                                     {"description", s.seriesDescription},
                                     {"modality", s.modality},
                                     {"files", s.fileCount()},
                                     {"dimensions", QJsonArray{s.dimensions[0], s.dimensions[1], s.dimensions[2]}},
                                     {"spacing", array3(s.spacing)},
                                     {"origin", array3(s.origin)},
                                     {"direction", array9(s.direction)},
                                     {"type", tfd::scalarTypeName(s.outputType)},
                                     {"range", QJsonValue()},
                                     {"warnings", QJsonArray::fromStringList(warnings)}};
            facts.lines << text("Series %1: %2 (%3 files): cannot be opened: %4").arg(i).arg(s.seriesDescription).arg(s.fileCount()).arg(loadError);
            addSeriesFacts(facts, s);
            seriesList.append(facts.json);
            lines << facts.lines;
            status = 1;
        }
        for (const auto& skipped : scan.skipped) {
            skippedList.append(QJsonObject{{"file", skipped.file}, {"reason", skipped.reason}});
            lines << text("Skipped %1: %2").arg(skipped.file, skipped.reason);
        }
        if (scan.series.empty()) status = 1;
    } else {
        StderrProgress progress(text("reading %1").arg(paths.value(0, text("the sample"))));
        auto volume = tfd::VolumeIO::open(source, progress, &error);
        if (volume) {
            VolumeFacts facts = describe(*volume, 0, volume->modality, int(std::max<qsizetype>(paths.size(), 1)), {});
            if (memory) addMemory(facts, *volume);
            seriesList.append(facts.json);
            lines << text("Source: %1").arg(source) << facts.lines;
        } else {
            const QString prefix = paths.value(0) + QStringLiteral(": ");
            const QString reason = error.startsWith(prefix) ? error.mid(prefix.size()) : error;
            skippedList.append(QJsonObject{{"file", paths.value(0)}, {"reason", reason}});
            lines << text("Skipped %1: %2").arg(paths.value(0), reason);
            status = 1;
        }
    }
    if (json)
        out() << QJsonDocument(QJsonObject{{"series", seriesList}, {"skipped", skippedList}}).toJson(QJsonDocument::Indented);
    else
        out() << lines.join(QLatin1Char('\n')) << Qt::endl;
    if (!json && status != 0 && seriesList.isEmpty()) err() << error << Qt::endl;
    return status;
}

namespace {

// "{index}" and "{number}" in an output name, for several series written in one run.
QString outputName(const QString& pattern, int index, int seriesNumber) {
    QString name = pattern;
    return name.replace(QStringLiteral("{index}"), QString::number(index)).replace(QStringLiteral("{number}"), QString::number(seriesNumber));
}

bool writeVolume(const tfd::Volume& volume, const QString& output) {
    for (const QString& w : volume.warnings) err() << text("warning: %1").arg(w) << Qt::endl;
    QString error;
    if (!tfd::VolumeIO::write(volume, output, &error)) {
        err() << error << Qt::endl;
        return false;
    }
    const auto& d = volume.dimensions();
    out() << text("Wrote %1 (%2 x %3 x %4%5, %6)")
                 .arg(output)
                 .arg(d[0])
                 .arg(d[1])
                 .arg(d[2])
                 .arg(volume.fieldCount() > 1 ? text(" x %1 fields").arg(volume.fieldCount()) : QString())
                 .arg(tfd::scalarTypeName(volume.primary().type()))
          << Qt::endl;
    return true;
}

}  // namespace

int commandConvert(const QStringList& paths, const ConvertArguments& a) {
    if (paths.isEmpty() || a.output.isEmpty()) {
        err() << text("convert needs PATH and -o OUT (.nrrd, .nhdr, .mha, .mhd, .nii, .nii.gz or .vti).") << Qt::endl;
        return 2;
    }
    const bool several = a.all || a.series.contains(QLatin1Char(','));
    if (several) {
        // One scan, every series asked for: a folder is read once however many series it holds.
        if (!a.output.contains(QStringLiteral("{index}")) && !a.output.contains(QStringLiteral("{number}"))) {
            err() << text("with --all or a list of series, -o needs {index} or {number} in the name (e.g. -o out/series_{index}.nii.gz).")
                  << Qt::endl;
            return 2;
        }
        std::vector<int> wanted;
        for (const QString& part : a.series.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            bool ok = false;
            const int n = part.trimmed().toInt(&ok);
            if (!ok || n < 0) {
                err() << text("--series takes series indices as `info` prints them: 0, 1, ... or a list 0,2,5.") << Qt::endl;
                return 2;
            }
            wanted.push_back(n);
        }
        StderrProgress scanProgress(text("scanning %1").arg(paths.front()));
        const auto scan = tfd::dicom::Importer::scan(paths.front(), scanProgress);
        if (a.all)
            for (int i = 0; i < int(scan.series.size()); ++i) wanted.push_back(i);
        int status = 0;
        for (int i : wanted) {
            if (i >= int(scan.series.size())) {
                err() << text("%1: there is no series %2 (the scan found %3).").arg(paths.front()).arg(i).arg(scan.series.size()) << Qt::endl;
                status = 1;
                continue;
            }
            const auto& s = scan.series[std::size_t(i)];
            StderrProgress loadProgress(text("reading series %1").arg(i));
            QString error;
            auto volume = tfd::dicom::Importer::load(s, loadProgress, &error, a.volume);
            if (!volume) {
                err() << error << Qt::endl;
                status = 1;
                continue;
            }
            if (!writeVolume(*volume, outputName(a.output, i, s.seriesNumber))) status = 1;
        }
        return status;
    }
    QString error;
    const QString source = a.volume >= 0 && !a.series.isEmpty() ? tfd::VolumeIO::dicomSeriesSource(paths.front(), a.series.toInt(), a.volume)
                                                                : sourceFrom(paths, a.series, a.raw, &error);
    if (source.isEmpty()) {
        err() << error << Qt::endl;
        return 2;
    }
    StderrProgress progress(text("reading %1").arg(paths.front()));
    auto volume = tfd::VolumeIO::open(source, progress, &error);
    if (!volume) {
        err() << error << Qt::endl;
        return 1;
    }
    return writeVolume(*volume, a.output) ? 0 : 1;
}

}  // namespace cli
