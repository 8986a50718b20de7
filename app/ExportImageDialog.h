#pragma once
// File > Export Image's options: the image size (the usual ones or any WxH typed) and whether a
// colour legend in data units goes at its right edge.

#include <QDialog>
#include <QSize>

class QCheckBox;
class QComboBox;
class QLabel;

namespace tfd::app {

class ExportImageDialog final : public QDialog {
    Q_OBJECT
public:
    ExportImageDialog(QSize viewSize, bool legendAvailable, QWidget* parent = nullptr);
    // The size typed or picked; an invalid size when it is not WxH from 1 to 16384.
    QSize imageSize() const;
    bool legend() const;

private:
    QComboBox* m_size;
    QCheckBox* m_legend;
    QLabel* m_problem;
};

}  // namespace tfd::app
