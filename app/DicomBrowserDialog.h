#pragma once
// The DICOM browser: the series a scan found, as patient / study / series, with modality, date,
// description, image count, dimensions, spacing and warnings; the files that were skipped, and
// why. Double-click or Open picks a series.

#include "tfd/DicomImport.h"

#include <QDialog>

class QLabel;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace tfd::app {

class DicomBrowserDialog : public QDialog {
    Q_OBJECT
public:
    DicomBrowserDialog(const QString& path, const dicom::ScanResult& scan, QWidget* parent = nullptr);

    // The chosen series' index in the scan, or -1.
    int selectedIndex() const;

private:
    void updateOpenButton();

    QTreeWidget* m_tree = nullptr;
    QTreeWidget* m_skipped = nullptr;
    QPushButton* m_open = nullptr;
};

}  // namespace tfd::app
