#pragma once
// File > Export Movie's options: the motion (a turntable in azimuth or elevation, a sweep of the
// clipping plane, a walk through the history's nodes), the turn, frames, frame rate, size and the
// colour legend. The file (.mp4, .webm, or a folder of PNGs) is chosen after.

#include "tfd/Movie.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace tfd::app {

class MovieDialog final : public QDialog {
    Q_OBJECT
public:
    MovieDialog(QSize viewSize, int historyNodes, bool legendAvailable, QWidget* parent = nullptr);
    // The request's motion, frames, rate, turn, size and legend; the caller adds the rest.
    MovieRequest request() const;

private:
    QComboBox* m_motion;
    QDoubleSpinBox* m_degrees;
    QSpinBox *m_frames, *m_fps, *m_width, *m_height;
    QCheckBox* m_legend;
};

}  // namespace tfd::app
