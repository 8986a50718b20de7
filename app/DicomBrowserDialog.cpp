#include "DicomBrowserDialog.h"

#include <QDate>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <map>

namespace tfd::app {

namespace {

constexpr int kIndexRole = Qt::UserRole + 1;

QString dicomDate(const QString& da) {
    const QDate d = QDate::fromString(da.left(8), QStringLiteral("yyyyMMdd"));
    return d.isValid() ? d.toString(Qt::ISODate) : da;
}

}  // namespace

DicomBrowserDialog::DicomBrowserDialog(const QString& path, const dicom::ScanResult& scan, QWidget* parent) : QDialog(parent) {
    setObjectName(QStringLiteral("dicomBrowser"));
    setWindowTitle(tr("DICOM Series in %1").arg(QFileInfo(path).fileName().isEmpty() ? path : QFileInfo(path).fileName()));
    resize(980, 520);
    auto* layout = new QVBoxLayout(this);
    for (const QString& note : scan.notes) layout->addWidget(new QLabel(note, this));

    m_tree = new QTreeWidget(this);
    m_tree->setObjectName(QStringLiteral("dicomSeriesTree"));
    m_tree->setHeaderLabels(
        {tr("Patient / study / series"), tr("Modality"), tr("Date"), tr("Images"), tr("Dimensions"), tr("Spacing (mm)"), tr("Warnings")});
    m_tree->setAlternatingRowColors(true);
    std::map<QString, QTreeWidgetItem*> patients, studies;
    for (int i = 0; i < int(scan.series.size()); ++i) {
        const dicom::Series& s = scan.series[std::size_t(i)];
        const QString patientKey = s.patientId + QLatin1Char('|') + s.patientName;
        QTreeWidgetItem*& patient = patients[patientKey];
        if (!patient) {
            patient = new QTreeWidgetItem(m_tree,
                                          {s.patientName.isEmpty() ? tr("(no name)") : QStringLiteral("%1 (%2)").arg(s.patientName, s.patientId)});
            patient->setFlags(Qt::ItemIsEnabled);
        }
        QTreeWidgetItem*& study = studies[s.studyUid + patientKey];
        if (!study) {
            study = new QTreeWidgetItem(patient,
                                        {s.studyDescription.isEmpty() ? tr("(study)") : s.studyDescription, QString(), dicomDate(s.studyDate)});
            study->setFlags(Qt::ItemIsEnabled);
        }
        const auto& d = s.dimensions;
        const QString title =
            QStringLiteral("%1  %2").arg(s.seriesNumber).arg(s.seriesDescription.isEmpty() ? tr("(no description)") : s.seriesDescription);
        auto* item = new QTreeWidgetItem(
            study,
            {title, s.modality, dicomDate(s.seriesDate.isEmpty() ? s.studyDate : s.seriesDate),
             s.volumes.empty() ? QString::number(s.slices.size()) : tr("%1 x %n volume(s)", nullptr, int(s.volumes.size())).arg(s.slices.size()),
             QStringLiteral("%1 x %2 x %3").arg(d[0]).arg(d[1]).arg(d[2]),
             QStringLiteral("%1 x %2 x %3").arg(s.spacing[0], 0, 'g', 4).arg(s.spacing[1], 0, 'g', 4).arg(s.spacing[2], 0, 'g', 4),
             s.warnings.join(QStringLiteral("; "))});
        item->setData(0, kIndexRole, i);
        item->setToolTip(6, s.warnings.join(QLatin1Char('\n')));
        if (!s.refusal.isEmpty()) {
            item->setFlags(Qt::ItemIsEnabled);  // listed, with why, but not openable
            for (int c = 0; c < item->columnCount(); ++c) item->setForeground(c, QColor(200, 60, 60));
        }
    }
    m_tree->expandAll();
    m_tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_tree->header()->setStretchLastSection(true);
    layout->addWidget(m_tree, 1);

    // The skipped files, folded away unless asked for.
    auto* skippedToggle = new QToolButton(this);
    skippedToggle->setObjectName(QStringLiteral("dicomSkippedToggle"));
    skippedToggle->setText(tr("%n file(s) skipped", nullptr, int(scan.skipped.size())));
    skippedToggle->setCheckable(true);
    skippedToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    skippedToggle->setArrowType(Qt::RightArrow);
    skippedToggle->setEnabled(!scan.skipped.empty());
    layout->addWidget(skippedToggle);
    m_skipped = new QTreeWidget(this);
    m_skipped->setObjectName(QStringLiteral("dicomSkippedList"));
    m_skipped->setHeaderLabels({tr("File"), tr("Reason")});
    m_skipped->setRootIsDecorated(false);
    for (const auto& s : scan.skipped) {
        auto* item = new QTreeWidgetItem(m_skipped, {QFileInfo(s.file).fileName(), s.reason});
        item->setToolTip(0, s.file);
    }
    m_skipped->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_skipped->setVisible(false);
    layout->addWidget(m_skipped);
    connect(skippedToggle, &QToolButton::toggled, this, [this, skippedToggle](bool on) {
        m_skipped->setVisible(on);
        skippedToggle->setArrowType(on ? Qt::DownArrow : Qt::RightArrow);
    });

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
    m_open = buttons->button(QDialogButtonBox::Open);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    connect(m_tree, &QTreeWidget::currentItemChanged, this, &DicomBrowserDialog::updateOpenButton);
    connect(m_tree, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
        if (item && item->data(0, kIndexRole).isValid() && (item->flags() & Qt::ItemIsSelectable)) accept();
    });
    // Start on the largest series that can be opened.
    QTreeWidgetItem* best = nullptr;
    for (QTreeWidgetItemIterator it(m_tree); *it; ++it)
        if ((*it)->data(0, kIndexRole).isValid() && ((*it)->flags() & Qt::ItemIsSelectable) &&
            (!best || (*it)->text(3).toInt() > best->text(3).toInt()))
            best = *it;
    if (best) m_tree->setCurrentItem(best);
    updateOpenButton();
}

int DicomBrowserDialog::selectedIndex() const {
    const QTreeWidgetItem* item = m_tree->currentItem();
    if (!item || !(item->flags() & Qt::ItemIsSelectable)) return -1;
    const QVariant index = item->data(0, kIndexRole);
    return index.isValid() ? index.toInt() : -1;
}

void DicomBrowserDialog::updateOpenButton() { m_open->setEnabled(selectedIndex() >= 0); }

}  // namespace tfd::app
