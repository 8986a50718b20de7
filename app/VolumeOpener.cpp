#include "VolumeOpener.h"

#include "DicomBrowserDialog.h"
#include "RawImportDialog.h"
#include "UserMessages.h"
#include "tfd/VolumeIO.h"

#include <QFileInfo>
#include <QMessageBox>

namespace tfd::app {

namespace {

// Formats whose header says everything: never mistaken for DICOM or raw by content or suffix.
bool isResearchFormat(const QString& fileName) {
    const QString lower = fileName.toLower();
    for (const char* suffix : {".nrrd", ".nhdr", ".mha", ".mhd", ".nii", ".nii.gz", ".hdr"})
        if (lower.endsWith(QLatin1String(suffix))) return true;
    return false;
}

}  // namespace

VolumeOpener::VolumeOpener(JobRunner& jobs, UserMessages& messages, QWidget* dialogParent)
    : m_jobs(jobs), m_messages(messages), m_dialogParent(dialogParent) {}

void VolumeOpener::fail(const QString& title, const QString& why) {
    m_messages.showError(title, why);
    emit openAbandoned();
    emit openFailed(why);
}

void VolumeOpener::showImportWarnings(const QString& source, const Volume& volume) {
    // Not modal: the volume is open and usable; the notice says what was done to it.
    auto* box = new QMessageBox(QMessageBox::Information, tr("Opened with Notes"),
                                tr("%1 was opened; please note:").arg(QFileInfo(VolumeIO::pathOf(source)).fileName()), QMessageBox::Close,
                                m_dialogParent);
    box->setObjectName(QStringLiteral("importWarnings"));
    box->setInformativeText(QStringLiteral("\u2022 ") + volume.warnings.join(QStringLiteral("\n\u2022 ")));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

void VolumeOpener::openSource(const QString& source) {
    if (m_loadJob) m_jobs.cancel(m_loadJob);
    m_messages.showStatus(tr("Opening %1...").arg(source));
    auto error = std::make_shared<QString>();
    m_loadJob = m_jobs.run<std::shared_ptr<Volume>>(
        tr("Opening %1").arg(QFileInfo(source).fileName().isEmpty() ? source : QFileInfo(source).fileName()),
        [source, error](JobControl& control) { return VolumeIO::open(source, control, error.get()); },
        [this, source, error](const JobOutcome& outcome, std::optional<std::shared_ptr<Volume>>& volume) {
            m_loadJob = 0;
            if (outcome.status == JobOutcome::Status::Cancelled) {
                m_messages.showStatus(tr("Opening %1 was cancelled.").arg(source), 5000);
                emit openAbandoned();
                return;
            }
            if (!volume || !*volume) return fail(tr("Open Volume"), outcome.status == JobOutcome::Status::Failed ? outcome.error : *error);
            emit volumeReady(source, *volume);
            if (!(*volume)->warnings.isEmpty()) showImportWarnings(source, **volume);
        });
}

void VolumeOpener::openPaths(const QStringList& paths) {
    if (paths.isEmpty()) return;
    if (paths.size() > 1) return openSource(VolumeIO::fieldsSource(paths));
    const QString& path = paths.front();
    const QFileInfo info(path);
    if (info.suffix().compare(QLatin1String("tfds"), Qt::CaseInsensitive) == 0) {
        emit sessionPicked(path);
        return;
    }
    const bool researchFormat = isResearchFormat(info.fileName());
    if (!researchFormat && dicom::Importer::canOpen(path)) return scanDicom(path);
    if (!researchFormat && info.isFile()) {
        bool complete = false;
        RawParameters::guessFromName(path, info.size(), &complete);
        const QString suffix = info.suffix().toLower();
        const bool rawSuffix = suffix == QLatin1String("raw") || suffix == QLatin1String("img") || suffix == QLatin1String("dat") ||
                               suffix == QLatin1String("vol");
        if (!complete && (rawSuffix || !suffix.isEmpty())) {
            RawImportDialog dialog(path, m_dialogParent);
            if (dialog.exec() == QDialog::Accepted) openSource(dialog.source());
            return;
        }
    }
    openSource(path);
}

void VolumeOpener::scanDicom(const QString& path) {
    if (m_scanJob) m_jobs.cancel(m_scanJob);
    m_messages.showStatus(tr("Looking for DICOM series in %1...").arg(path));
    m_scanJob = m_jobs.run<std::shared_ptr<const dicom::ScanResult>>(
        tr("Scanning %1").arg(QFileInfo(path).fileName()),
        [path](JobControl& control) { return std::make_shared<const dicom::ScanResult>(dicom::Importer::scan(path, control)); },
        [this, path](const JobOutcome& outcome, std::optional<std::shared_ptr<const dicom::ScanResult>>& scan) {
            m_scanJob = 0;
            if (outcome.status == JobOutcome::Status::Cancelled) return m_messages.showStatus(tr("Scanning %1 was cancelled.").arg(path), 5000);
            if (outcome.status == JobOutcome::Status::Failed || !scan || !*scan) return m_messages.showError(tr("Open DICOM"), outcome.error);
            const auto& result = **scan;
            int openable = 0, only = -1;
            for (int i = 0; i < int(result.series.size()); ++i)
                if (result.series[std::size_t(i)].refusal.isEmpty()) ++openable, only = i;
            emit dicomScanned(path, int(result.series.size()));
            if (openable == 1 && result.series.size() == 1) return openScannedSeries(path, *scan, only);
            if (result.series.empty()) {
                QStringList reasons;
                for (const auto& s : result.skipped) {
                    if (reasons.size() == 5) break;
                    reasons << QStringLiteral("%1: %2").arg(QFileInfo(s.file).fileName(), s.reason);
                }
                return m_messages.showError(tr("Open DICOM"), tr("%1 holds no DICOM series that can be opened (%2 files skipped).\n%3")
                                                                  .arg(path)
                                                                  .arg(result.skipped.size())
                                                                  .arg(reasons.join(QLatin1Char('\n'))));
            }
            DicomBrowserDialog browser(path, result, m_dialogParent);
            if (browser.exec() == QDialog::Accepted && browser.selectedIndex() >= 0) openScannedSeries(path, *scan, browser.selectedIndex());
        });
}

void VolumeOpener::openScannedSeries(const QString& path, const std::shared_ptr<const dicom::ScanResult>& scan, int index) {
    if (m_loadJob) m_jobs.cancel(m_loadJob);
    const QString source = VolumeIO::dicomSeriesSource(path, index);
    const dicom::Series& series = scan->series[std::size_t(index)];
    const QString label = series.seriesDescription.isEmpty() ? tr("series %1").arg(series.seriesNumber) : series.seriesDescription;
    m_messages.showStatus(tr("Opening %1...").arg(label));
    auto error = std::make_shared<QString>();
    // The scan is kept: loading does not read the headers again.
    m_loadJob = m_jobs.run<std::shared_ptr<Volume>>(
        tr("Opening %1").arg(label),
        [scan, index, error](JobControl& control) { return dicom::Importer::load(scan->series[std::size_t(index)], control, error.get()); },
        [this, source, error, scan](const JobOutcome& outcome, std::optional<std::shared_ptr<Volume>>& volume) {
            m_loadJob = 0;
            if (outcome.status == JobOutcome::Status::Cancelled) {
                m_messages.showStatus(tr("Opening was cancelled."), 5000);
                emit openAbandoned();
                return;
            }
            if (!volume || !*volume) return fail(tr("Open DICOM"), outcome.status == JobOutcome::Status::Failed ? outcome.error : *error);
            if (!scan->skipped.empty())
                (*volume)->warnings << tr("%n file(s) in the folder were skipped (File > Open DICOM Folder lists them).", nullptr,
                                          int(scan->skipped.size()));
            emit volumeReady(source, *volume);
            if (!(*volume)->warnings.isEmpty()) showImportWarnings(source, **volume);
        });
}

}  // namespace tfd::app
