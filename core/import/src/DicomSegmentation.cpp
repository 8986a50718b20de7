#include "DicomSegmentation.h"

#include "tfd/LabelMap.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <dcmtk/dcmfg/fgfracon.h>
#include <dcmtk/dcmfg/fgpixmsr.h>
#include <dcmtk/dcmfg/fgplanor.h>
#include <dcmtk/dcmfg/fgplanpo.h>
#include <dcmtk/dcmfg/fgseg.h>
#include <dcmtk/dcmiod/cielabutil.h>
#include <dcmtk/dcmseg/segdoc.h>
#include <dcmtk/dcmseg/segment.h>
#include <dcmtk/dcmseg/segutils.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace tfd::labels::detail {

namespace {

// lupdate files these under the namespace.
QString tr(const char* text) { return QCoreApplication::translate("tfd::labels::detail", text); }

OFString number(double v) { return OFString(QByteArray::number(v, 'g', 10).constData()); }

}  // namespace

bool isDicomFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return false;
    const QByteArray head = file.read(132);
    return head.size() == 132 && head.mid(128, 4) == "DICM";
}

std::shared_ptr<DerivedField> readDicomSegmentation(const QString& path, const Volume& image, QString* error) {
    const QString name = QFileInfo(path).fileName();
    auto fail = [&](const QString& why) {
        if (error) *error = tr("The label map %1 %2").arg(name, why);
        return nullptr;
    };
    DcmSegmentation* loaded = nullptr;
    const OFCondition status = DcmSegmentation::loadFile(QFile::encodeName(path).constData(), loaded);
    std::unique_ptr<DcmSegmentation> seg(loaded);
    if (status.bad() || !seg) return fail(tr("is not a DICOM segmentation DCMTK reads (%1).").arg(QString::fromLatin1(status.text())));
    // Placed by patient coordinates, which only mean the same in the same frame of reference: a
    // segmentation made on another scan (or before a registration) would land on the wrong voxels.
    OFString frameOfReference;
    seg->getFrameOfReference().getFrameOfReferenceUID(frameOfReference);
    const QString segFrame = QString::fromLatin1(frameOfReference.c_str()).trimmed();
    if (!image.frameOfReference.isEmpty() && !segFrame.isEmpty() && segFrame != image.frameOfReference)
        return fail(tr("belongs to another frame of reference (%1) than the image (%2): it was made on another scan, or the image was "
                       "registered since.")
                        .arg(segFrame, image.frameOfReference));
    const bool fractional = seg->getSegmentationType() == DcmSegTypes::ST_FRACTIONAL;
    // The frames' size and the value that means 100 % (fractional): dcmseg keeps them to itself,
    // the dataset has them.
    Uint16 rows = 0, columns = 0, maximum = 255;
    DcmFileFormat file;
    if (file.loadFile(QFile::encodeName(path).constData()).good()) {
        file.getDataset()->findAndGetUint16(DCM_Rows, rows);
        file.getDataset()->findAndGetUint16(DCM_Columns, columns);
        file.getDataset()->findAndGetUint16(DCM_MaximumFractionalValue, maximum);
    }
    if (rows == 0 || columns == 0) return fail(tr("has no rows and columns."));
    const double threshold = fractional ? 0.5 * std::max<Uint16>(maximum, 1) : 0.5;
    FGInterface& groups = seg->getFunctionalGroups();
    const auto& dims = image.dimensions();
    const auto& o = image.origin();
    const auto& d = image.direction();
    const auto& s = image.spacing();
    std::vector<std::uint16_t> values(image.voxelCount(), 0);
    std::size_t placed = 0, outside = 0;
    const std::size_t frames = seg->getNumberOfFrames();
    for (std::size_t f = 0; f < frames; ++f) {
        auto* position = dynamic_cast<FGPlanePosPatient*>(groups.get(Uint32(f), DcmFGTypes::EFG_PLANEPOSPATIENT));
        auto* orientation = dynamic_cast<FGPlaneOrientationPatient*>(groups.get(Uint32(f), DcmFGTypes::EFG_PLANEORIENTPATIENT));
        auto* measures = dynamic_cast<FGPixelMeasures*>(groups.get(Uint32(f), DcmFGTypes::EFG_PIXELMEASURES));
        auto* segmentation = dynamic_cast<FGSegmentation*>(groups.get(Uint32(f), DcmFGTypes::EFG_SEGMENTATION));
        if (!position || !orientation || !measures || !segmentation)
            return fail(tr("has a frame (%1) without its plane position, orientation, pixel spacing or segment number.").arg(f + 1));
        Float64 ipp[3] = {0, 0, 0}, iop[6] = {1, 0, 0, 0, 1, 0}, spacing[2] = {1, 1};
        position->getImagePositionPatient(ipp[0], ipp[1], ipp[2]);
        orientation->getImageOrientationPatient(iop[0], iop[1], iop[2], iop[3], iop[4], iop[5]);
        measures->getPixelSpacing(spacing[0], 0);
        measures->getPixelSpacing(spacing[1], 1);
        Uint16 segment = 0;
        segmentation->getReferencedSegmentNumber(segment);
        const DcmIODTypes::Frame* frame = seg->getFrame(f);
        if (!frame) return fail(tr("has no pixel data for frame %1.").arg(f + 1));
        std::unique_ptr<DcmIODTypes::Frame> unpacked(fractional ? nullptr : DcmSegUtils::unpackBinaryFrame(frame, rows, columns));
        const Uint8* pixels = fractional ? frame->pixData : unpacked ? unpacked->pixData : nullptr;
        if (!pixels || (fractional ? frame->length : unpacked->length) < std::size_t(rows) * columns)
            return fail(tr("has a frame (%1) shorter than its %2 x %3 pixels.").arg(f + 1).arg(columns).arg(rows));
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c) {
                const double v = pixels[std::size_t(r) * columns + std::size_t(c)];
                if (fractional ? v <= threshold : v == 0) continue;
                // Patient position: IOP's first triple runs along a row (columns grow), the second
                // down a column (rows grow); PixelSpacing is (between rows, between columns).
                double p[3];
                for (int k = 0; k < 3; ++k) p[k] = ipp[k] + c * spacing[1] * iop[k] + r * spacing[0] * iop[3 + k];
                int idx[3];
                bool inside = true;
                for (int axis = 0; axis < 3 && inside; ++axis) {
                    double t = 0;  // D^T (p - o) / s
                    for (int k = 0; k < 3; ++k) t += d[std::size_t(k * 3 + axis)] * (p[k] - o[std::size_t(k)]);
                    idx[axis] = int(std::lround(t / s[std::size_t(axis)]));
                    inside = idx[axis] >= 0 && idx[axis] < dims[std::size_t(axis)];
                }
                if (!inside) {
                    ++outside;
                    continue;
                }
                values[image.index(idx[0], idx[1], idx[2])] = segment;
                ++placed;
            }
    }
    if (placed == 0 && outside > 0)
        return fail(tr("does not overlap the image: none of its %1 segmented pixels lies in the image's grid.").arg(outside));
    std::vector<Segment> segments;
    for (std::size_t n = 1; n <= seg->getNumberOfSegments(); ++n) {
        DcmSegment* segment = seg->getSegment(n);
        if (!segment) continue;
        OFString label;
        segment->getSegmentLabel(label);
        Uint16 lab[3] = {0, 0, 0};
        QColor colour = defaultColour(int(n) - 1);
        if (segment->getRecommendedDisplayCIELabValue(lab[0], lab[1], lab[2]).good() && (lab[0] || lab[1] || lab[2])) {
            double r = 0, g = 0, b = 0;
            IODCIELabUtil::dicomLab2RGB(r, g, b, lab[0], lab[1], lab[2]);
            colour = QColor::fromRgbF(float(std::clamp(r, 0.0, 1.0)), float(std::clamp(g, 0.0, 1.0)), float(std::clamp(b, 0.0, 1.0)));
        }
        segments.push_back({int(n), label.empty() ? tr("Segment %1").arg(n) : QString::fromUtf8(label.c_str()), colour});
    }
    return makeLabelField(dims, values, segments, path);
}

namespace {

// What a binary and a fractional segmentation share: the identifiers (the image's frame of
// reference where it has one: readers place the frames by it; a new one for images from other
// formats), the frames' dimension index (segment, then position along the slices) and the
// geometry every frame has.
void setUpFrames(DcmSegmentation& seg, const Volume& image) {
    char uid[100];
    seg.getStudy().setStudyInstanceUID(dcmGenerateUniqueIdentifier(uid, SITE_STUDY_UID_ROOT));
    seg.getSeries().setSeriesInstanceUID(dcmGenerateUniqueIdentifier(uid, SITE_SERIES_UID_ROOT));
    seg.getFrameOfReference().setFrameOfReferenceUID(image.frameOfReference.isEmpty() ? OFString(dcmGenerateUniqueIdentifier(uid, SITE_UID_ROOT))
                                                                                      : OFString(image.frameOfReference.toLatin1().constData()));
    seg.getSegmentationSeriesModule().setSeriesNumber("1");
    const OFString organisation = dcmGenerateUniqueIdentifier(uid, SITE_UID_ROOT);
    seg.getDimensions().addDimensionIndex(DCM_ReferencedSegmentNumber, organisation, DCM_SegmentIdentificationSequence, "Segment");
    seg.getDimensions().addDimensionIndex(DCM_ImagePositionPatient, organisation, DCM_PlanePositionSequence, "Position");
    seg.setCheckFGOnWrite(OFFalse);
    seg.setCheckDimensionsOnWrite(OFFalse);
    const auto& d = image.direction();
    const auto& s = image.spacing();
    FGPixelMeasures measures;
    measures.setPixelSpacing(number(s[1]) + "\\" + number(s[0]));
    measures.setSliceThickness(number(s[2]));
    seg.addForAllFrames(measures);
    std::unique_ptr<FGPlaneOrientationPatient> orientation(
        FGPlaneOrientationPatient::createMinimal(number(d[0]), number(d[3]), number(d[6]), number(d[1]), number(d[4]), number(d[7])));
    seg.addForAllFrames(*orientation);
}

// A segment with the name and colour; its number in *number.
OFCondition addSegment(DcmSegmentation& seg, const QString& name, const QColor& colour, Uint16* number) {
    DcmSegment* segment = nullptr;
    OFCondition status = DcmSegment::create(segment, OFString(name.toUtf8().constData()), CodeSequenceMacro("85756007", "SCT", "Tissue"),
                                            CodeSequenceMacro("85756007", "SCT", "Tissue"), DcmSegTypes::SAT_MANUAL);
    if (status.bad()) return status;
    double lab[3];
    IODCIELabUtil::rgb2DicomLab(lab[0], lab[1], lab[2], colour.redF(), colour.greenF(), colour.blueF());
    segment->setRecommendedDisplayCIELabValue(Uint16(lab[0]), Uint16(lab[1]), Uint16(lab[2]));
    status = seg.addSegment(segment, *number);
    if (status.bad()) delete segment;
    return status;
}

// The frame of slice z of a segment, at the slice's patient position.
OFCondition addFrame(DcmSegmentation& seg, const Volume& image, Uint8* pixels, Uint16 segment, int z) {
    const auto& d = image.direction();
    const auto& o = image.origin();
    const double dz = image.spacing()[2];
    std::array<double, 3> p{};
    for (int k = 0; k < 3; ++k) p[std::size_t(k)] = o[std::size_t(k)] + d[std::size_t(k * 3 + 2)] * z * dz;
    std::unique_ptr<FGPlanePosPatient> position(FGPlanePosPatient::createMinimal(number(p[0]), number(p[1]), number(p[2])));
    FGFrameContent content;
    content.setDimensionIndexValues(segment, 0);
    content.setDimensionIndexValues(Uint32(z + 1), 1);
    OFVector<FGBase*> perFrame{position.get(), &content};
    return seg.addFrame(pixels, segment, perFrame);
}

}  // namespace

bool writeDicomSegmentation(const DerivedField& labels, const Volume& image, const QString& path, QString* error) {
    auto fail = [&](const QString& why) {
        if (error) *error = tr("%1 could not be written: %2").arg(path, why);
        return false;
    };
    const auto& dims = image.dimensions();
    if (dims[0] > 65535 || dims[1] > 65535) return fail(tr("the slices are larger than DICOM's 65535 pixels"));
    DcmSegmentation* created = nullptr;
    OFCondition status = DcmSegmentation::createBinarySegmentation(created, Uint16(dims[1]), Uint16(dims[0]),
                                                                   IODGeneralEquipmentModule::EquipmentInfo("TF Designer", "TF Designer", "1", "1"),
                                                                   ContentIdentificationMacro("1", "LABELS", "TF Designer label map", "TF Designer"));
    std::unique_ptr<DcmSegmentation> seg(created);
    if (status.bad() || !seg) return fail(QString::fromLatin1(status.text()));
    setUpFrames(*seg, image);
    const std::uint16_t* words = labels.words();
    const std::size_t slice = std::size_t(dims[0]) * std::size_t(dims[1]);
    std::vector<Uint8> pixels(slice);
    for (const Segment& s0 : segmentsOf(labels)) {
        Uint16 number0 = 0;
        if (addSegment(*seg, s0.name, s0.colour, &number0).bad()) return fail(tr("segment %1 could not be added").arg(s0.value));
        for (int z = 0; z < dims[2]; ++z) {
            bool any = false;
            for (std::size_t i = 0; i < slice; ++i) any |= (pixels[i] = words[std::size_t(z) * slice + i] == s0.value ? 1 : 0) != 0;
            if (!any) continue;
            status = addFrame(*seg, image, pixels.data(), number0, z);
            if (status.bad()) return fail(QString::fromLatin1(status.text()));
        }
    }
    status = seg->saveFile(QFile::encodeName(path).constData());
    if (status.bad()) return fail(QString::fromLatin1(status.text()));
    return true;
}

bool writeFractionalDicomSegmentation(const DerivedField& probability, const Volume& image, const QString& name, const QColor& colour,
                                      const QString& path, QString* error) {
    auto fail = [&](const QString& why) {
        if (error) *error = tr("%1 could not be written: %2").arg(path, why);
        return false;
    };
    const auto& dims = image.dimensions();
    if (dims[0] > 65535 || dims[1] > 65535) return fail(tr("the slices are larger than DICOM's 65535 pixels"));
    if (probability.voxelCount() != image.voxelCount()) return fail(tr("the probability is not on the image's grid"));
    DcmSegmentation* created = nullptr;
    OFCondition status = DcmSegmentation::createFractionalSegmentation(
        created, Uint16(dims[1]), Uint16(dims[0]), DcmSegTypes::SFT_PROBABILITY, Uint16(kMaximumFraction),
        IODGeneralEquipmentModule::EquipmentInfo("TF Designer", "TF Designer", "1", "1"),
        ContentIdentificationMacro("1", "PROBABILITY", "TF Designer classification", "TF Designer"));
    std::unique_ptr<DcmSegmentation> seg(created);
    if (status.bad() || !seg) return fail(QString::fromLatin1(status.text()));
    setUpFrames(*seg, image);
    Uint16 segment = 0;
    if (addSegment(*seg, name, colour, &segment).bad()) return fail(tr("the segment could not be added"));
    const std::size_t slice = std::size_t(dims[0]) * std::size_t(dims[1]);
    std::vector<Uint8> pixels(slice);
    for (int z = 0; z < dims[2]; ++z) {
        bool any = false;
        for (std::size_t i = 0; i < slice; ++i) {
            const float p = std::clamp(probability.value(std::size_t(z) * slice + i), 0.f, 1.f);
            any |= (pixels[i] = Uint8(std::lround(p * kMaximumFraction))) != 0;
        }
        if (!any) continue;  // a slice with nothing in it has no frame, as in a binary one
        status = addFrame(*seg, image, pixels.data(), segment, z);
        if (status.bad()) return fail(QString::fromLatin1(status.text()));
    }
    status = seg->saveFile(QFile::encodeName(path).constData());
    if (status.bad()) return fail(QString::fromLatin1(status.text()));
    return true;
}

}  // namespace tfd::labels::detail
