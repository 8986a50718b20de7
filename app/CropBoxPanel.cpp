#include "CropBoxPanel.h"

#include "tfd/Document.h"
#include "tfd/JobRunner.h"
#include "tfd/VolumeIO.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPointer>
#include <QPushButton>

#include <cmath>

namespace tfd::app {

CropBoxPanel::CropBoxPanel(Document* document, QWidget* parent) : QGroupBox(tr("Cropping"), parent), m_doc(document) {
    setObjectName(QStringLiteral("cropBoxPanel"));
    auto* grid = new QGridLayout(this);
    m_enabled = new QCheckBox(tr("Crop to a box"), this);
    m_enabled->setObjectName(QStringLiteral("cropEnabled"));
    m_enabled->setToolTip(tr("Show only part of the volume; drag the box's handles in the 3D view to move its faces"));
    grid->addWidget(m_enabled, 0, 0, 1, 3);
    m_keep = new QComboBox(this);
    m_keep->setObjectName(QStringLiteral("cropKeep"));
    m_keep->addItem(tr("Keep the inside"), true);
    m_keep->addItem(tr("Remove the inside"), false);
    m_keep->setToolTip(tr("Keep what lies in the box, or scoop the box out of the volume"));
    grid->addWidget(m_keep, 1, 0, 1, 2);
    m_units = new QComboBox(this);
    m_units->setObjectName(QStringLiteral("cropUnits"));
    m_units->addItem(tr("voxels"), int(Units::Voxels));
    m_units->addItem(tr("mm"), int(Units::Millimetres));
    m_units->setToolTip(tr("Voxels: the first and last voxel kept along each grid axis. mm: the faces' distance from the grid's first face"));
    grid->addWidget(m_units, 1, 2);
    grid->addWidget(new QLabel(tr("from"), this), 2, 1, Qt::AlignCenter);
    grid->addWidget(new QLabel(tr("to"), this), 2, 2, Qt::AlignCenter);
    const QString axes[3] = {tr("x (columns):"), tr("y (rows):"), tr("z (slices):")};
    static const char* const names[6] = {"cropX0", "cropX1", "cropY0", "cropY1", "cropZ0", "cropZ1"};
    for (int a = 0; a < 3; ++a) {
        grid->addWidget(new QLabel(axes[a], this), 3 + a, 0);
        for (int side = 0; side < 2; ++side) {
            auto* spin = new QDoubleSpinBox(this);
            spin->setObjectName(QLatin1String(names[2 * a + side]));
            spin->setKeyboardTracking(false);  // typing "120" is one edit, not three
            m_bounds[std::size_t(2 * a + side)] = spin;
            grid->addWidget(spin, 3 + a, 1 + side);
            connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &CropBoxPanel::applyBox);
        }
    }
    m_whole = new QPushButton(tr("Whole volume"), this);
    m_whole->setObjectName(QStringLiteral("cropWhole"));
    m_whole->setToolTip(tr("Put the box's faces back on the volume's"));
    grid->addWidget(m_whole, 6, 0, 1, 1);
    m_crop = new QPushButton(tr("Crop to Box"), this);
    m_crop->setObjectName(QStringLiteral("cropToBox"));
    m_crop->setToolTip(tr("Replace the volume by the box's voxels: less memory, and what exports write (undoable)"));
    grid->addWidget(m_crop, 6, 1, 1, 2);

    connect(m_enabled, &QCheckBox::toggled, this, [this](bool on) {
        if (m_updating) return;
        CropBox box = m_doc->viewState().crop;
        box.enabled = on;
        m_doc->editCropBox(box, on ? tr("Show the crop box") : tr("Hide the crop box"));
    });
    connect(m_keep, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        if (m_updating) return;
        CropBox box = m_doc->viewState().crop;
        box.keepInside = m_keep->currentData().toBool();
        m_doc->editCropBox(box, box.keepInside ? tr("Keep the crop box's inside") : tr("Remove the crop box's inside"));
    });
    connect(m_units, qOverload<int>(&QComboBox::currentIndexChanged), this, &CropBoxPanel::showBox);
    connect(m_whole, &QPushButton::clicked, this, [this] {
        CropBox box = m_doc->viewState().crop;
        box.lower = QVector3D(0.f, 0.f, 0.f);
        box.upper = QVector3D(1.f, 1.f, 1.f);
        m_doc->editCropBox(box, tr("Crop box on the whole volume"));
    });
    connect(m_crop, &QPushButton::clicked, this, &CropBoxPanel::cropToBoxRequested);
    connect(m_doc, &Document::viewStateChanged, this, &CropBoxPanel::showBox);
    connect(m_doc, &Document::volumeChanged, this, &CropBoxPanel::showBox);
    showBox();
}

void CropBoxPanel::cropToBox(Document& document, JobRunner& jobs, const std::function<void(const QString&)>& failed) {
    const auto volume = document.volume();
    const CropBox box = document.viewState().crop.normalised();
    if (!volume || box.isTrivial() || !box.keepInside) return;
    const auto range = box.voxelRange(volume->dimensions());
    // A reduced copy (a scan larger than the memory): its box is read again from the file, at
    // full resolution (reduced again only if even the box does not fit), so the user designs on
    // the whole scan and looks at a part of it in full detail (issue 24).
    const QString source = document.volumeSource();
    if (volume->reducedBy > 1 && !document.sourceCrop() && VolumeIO::canReadBox(source)) {
        const int f = volume->reducedBy;
        std::array<int, 6> full{};
        for (std::size_t a = 0; a < 3; ++a) {
            full[2 * a] = range[2 * a] * f;
            full[2 * a + 1] = std::min(volume->fullDimensions[a] - 1, (range[2 * a + 1] + 1) * f - 1);
        }
        // The reduction the source asked for (reduce:N:) no longer applies: the box is its own.
        const QString boxed = VolumeIO::boxSource(VolumeIO::unreducedSource(source), full);
        auto error = std::make_shared<QString>();
        auto result = std::make_shared<std::shared_ptr<const Volume>>();
        jobs.submit(
            tr("Reading the box at full resolution"),
            [boxed, error, result](JobControl& control) { *result = VolumeIO::open(boxed, control, error.get()); },
            [doc = QPointer<Document>(&document), volume, range, boxed, error, result, failed](const JobOutcome& outcome) {
                if (!doc || doc->volume() != volume || outcome.status == JobOutcome::Status::Cancelled) return;
                if (outcome.status == JobOutcome::Status::Failed || !*result) {
                    if (failed) failed(outcome.status == JobOutcome::Status::Failed ? outcome.error : *error);
                    return;
                }
                doc->cropVolumeFromSource(*result, boxed, range, tr("Crop to box (full resolution)"));
            });
        return;
    }
    auto result = std::make_shared<std::shared_ptr<const Volume>>();
    jobs.submit(
        tr("Cropping the volume to the box"), [volume, range, result](JobControl&) { *result = cropVolume(*volume, range); },
        [doc = QPointer<Document>(&document), volume, range, result](const JobOutcome& outcome) {
            // Another volume opened meanwhile: this crop is of the old one.
            if (!doc || outcome.status != JobOutcome::Status::Finished || doc->volume() != volume || !*result) return;
            doc->cropVolume(*result, range, tr("Crop to box"));
        });
}

CropBoxPanel::Units CropBoxPanel::units() const { return Units(m_units->currentData().toInt()); }

void CropBoxPanel::showBox() {
    m_updating = true;
    const auto& volume = m_doc->volume();
    const CropBox box = m_doc->viewState().crop.normalised();
    m_enabled->setChecked(box.enabled);
    m_keep->setCurrentIndex(box.keepInside ? 0 : 1);
    const bool on = volume && box.enabled;
    for (QWidget* w : std::initializer_list<QWidget*>{m_keep, m_units, m_whole}) w->setEnabled(on);
    m_crop->setEnabled(on && box.keepInside && !box.isTrivial());
    m_enabled->setEnabled(bool(volume));
    if (volume) {
        const auto& dims = volume->dimensions();
        const auto range = box.voxelRange(dims);
        for (int a = 0; a < 3; ++a) {
            const double length = double(dims[std::size_t(a)]) * volume->spacing()[std::size_t(a)];
            for (int side = 0; side < 2; ++side) {
                QDoubleSpinBox* spin = m_bounds[std::size_t(2 * a + side)];
                spin->setEnabled(on);
                if (units() == Units::Voxels) {
                    spin->setDecimals(0);
                    spin->setRange(0, dims[std::size_t(a)] - 1);
                    spin->setSingleStep(1);
                    spin->setSuffix(QString());
                    spin->setValue(range[std::size_t(2 * a + side)]);
                } else {
                    spin->setDecimals(1);
                    spin->setRange(0, length);
                    spin->setSingleStep(std::max(0.1, volume->spacing()[std::size_t(a)]));
                    spin->setSuffix(tr(" mm"));
                    spin->setValue(double(side ? box.upper[a] : box.lower[a]) * length);
                }
            }
        }
    } else {
        for (QDoubleSpinBox* spin : m_bounds) spin->setEnabled(false);
    }
    m_updating = false;
}

void CropBoxPanel::applyBox() {
    const auto& volume = m_doc->volume();
    if (m_updating || !volume) return;
    const CropBox current = m_doc->viewState().crop;
    CropBox box;
    if (units() == Units::Voxels) {
        std::array<int, 6> range{};
        for (std::size_t i = 0; i < 6; ++i) range[i] = int(std::lround(m_bounds[i]->value()));
        box = CropBox::fromVoxelRange(range, volume->dimensions());
    } else {
        for (int a = 0; a < 3; ++a) {
            const double length = double(volume->dimensions()[std::size_t(a)]) * volume->spacing()[std::size_t(a)];
            box.lower[a] = float(m_bounds[std::size_t(2 * a)]->value() / length);
            box.upper[a] = float(m_bounds[std::size_t(2 * a + 1)]->value() / length);
        }
    }
    box.enabled = current.enabled;
    box.keepInside = current.keepInside;
    m_doc->editCropBox(box, tr("Move the crop box"));
}

}  // namespace tfd::app
