#include "tfd/VolumeIO.h"
#include "tfd/SamplePhantom.h"

#include "ResearchFormats.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace tfd {

namespace {
const QString kSamplePrefix = QStringLiteral("sample:");
}  // namespace

QString VolumeIO::sampleSource(int size) { return size > 0 ? kSamplePrefix + QString::number(size) : kSamplePrefix; }

bool VolumeIO::isSample(const QString& source) { return source.startsWith(kSamplePrefix); }

std::shared_ptr<Volume> VolumeIO::open(const QString& source, JobControl& control, QString* error) {
    auto fail = [&](const QString& why) -> std::shared_ptr<Volume> {
        if (error) *error = why;
        return nullptr;
    };
    try {
        if (isSample(source)) {
            bool ok = true;
            const QString arg = source.mid(kSamplePrefix.size());
            const int size = arg.isEmpty() ? SamplePhantom::kDefaultSize : arg.toInt(&ok);
            if (!ok || size < 8 || size > 1024)
                return fail(tr("The sample size \"%1\" must be a whole number from 8 to 1024.").arg(arg));
            control.setProgress(0.0);
            auto volume = SamplePhantom::create(size);
            control.setProgress(1.0);
            return volume;
        }
        const QFileInfo info(source);
        if (!info.exists()) return fail(tr("%1: no such file or folder.").arg(source));
        if (!info.isReadable()) return fail(tr("%1: the file cannot be read (permission denied).").arg(source));
        const QString suffix = info.suffix().toLower();
        if (suffix == QLatin1String("nrrd") || suffix == QLatin1String("nhdr")) return io::readNrrd(source, control, error);
        if (suffix == QLatin1String("mha") || suffix == QLatin1String("mhd")) return io::readMetaImage(source, control, error);
        return fail(tr("%1: no reader for this kind of file is available in this build (NRRD and MetaImage are).").arg(source));
    } catch (const VolumeError& e) {
        return fail(tr("%1: %2").arg(source, QString::fromUtf8(e.what())));
    } catch (const std::bad_alloc&) {
        return fail(tr("%1: not enough memory to hold the volume.").arg(source));
    }
}

QStringList VolumeIO::nameFilters() {
    return {tr("Volumes (*.nrrd *.nhdr *.mha *.mhd)"), tr("NRRD (*.nrrd *.nhdr)"), tr("MetaImage (*.mha *.mhd)"), tr("All files (*)")};
}

}  // namespace tfd
