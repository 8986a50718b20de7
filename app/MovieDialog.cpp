#include "MovieDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QSpinBox>
#include <QStandardItemModel>

namespace tfd::app {

MovieDialog::MovieDialog(QSize viewSize, int historyNodes, bool legendAvailable, QWidget* parent)
    : QDialog(parent),
      m_motion(new QComboBox(this)),
      m_degrees(new QDoubleSpinBox(this)),
      m_frames(new QSpinBox(this)),
      m_fps(new QSpinBox(this)),
      m_width(new QSpinBox(this)),
      m_height(new QSpinBox(this)),
      m_legend(new QCheckBox(tr("Colour legend (scalar bar in data units)"), this)) {
    setWindowTitle(tr("Export Movie"));
    setObjectName(QStringLiteral("movieDialog"));
    m_motion->setObjectName(QStringLiteral("movieMotion"));
    m_motion->addItem(tr("Turntable (around the vertical axis)"), int(MovieMotion::Azimuth));
    m_motion->addItem(tr("Turntable (over the top)"), int(MovieMotion::Elevation));
    m_motion->addItem(tr("Sweep of the clipping plane"), int(MovieMotion::ClipSweep));
    m_motion->addItem(tr("Sweep of the crop box's top face"), int(MovieMotion::CropSweep));
    m_motion->addItem(tr("Walk through the history's %n node(s)", nullptr, historyNodes), int(MovieMotion::HistoryWalk));
    if (historyNodes == 0)
        if (auto* model = qobject_cast<QStandardItemModel*>(m_motion->model())) model->item(3)->setEnabled(false);
    m_degrees->setObjectName(QStringLiteral("movieDegrees"));
    m_degrees->setRange(-3600.0, 3600.0);
    m_degrees->setValue(360.0);
    m_degrees->setSuffix(tr(" degrees"));
    m_frames->setObjectName(QStringLiteral("movieFrames"));
    m_frames->setRange(1, 100000);
    m_frames->setValue(360);
    m_fps->setObjectName(QStringLiteral("movieFps"));
    m_fps->setRange(1, 240);
    m_fps->setValue(30);
    m_fps->setSuffix(tr(" frames/s"));
    for (QSpinBox* s : {m_width, m_height}) s->setRange(16, 7680);
    m_width->setObjectName(QStringLiteral("movieWidth"));
    m_height->setObjectName(QStringLiteral("movieHeight"));
    m_width->setValue(viewSize.width() & ~1);
    m_height->setValue(viewSize.height() & ~1);
    m_legend->setObjectName(QStringLiteral("movieLegend"));
    m_legend->setEnabled(legendAvailable);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Motion:"), m_motion);
    form->addRow(tr("Turn:"), m_degrees);
    form->addRow(tr("Frames:"), m_frames);
    form->addRow(tr("Rate:"), m_fps);
    auto* size = new QHBoxLayout;
    size->addWidget(m_width);
    size->addWidget(m_height);
    form->addRow(tr("Size (width, height):"), size);
    form->addRow(m_legend);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    // The turn means something for turntables only.
    connect(m_motion, &QComboBox::currentIndexChanged, this, [this] {
        const auto motion = MovieMotion(m_motion->currentData().toInt());
        m_degrees->setEnabled(motion == MovieMotion::Azimuth || motion == MovieMotion::Elevation);
    });
}

MovieRequest MovieDialog::request() const {
    MovieRequest q;
    q.motion = MovieMotion(m_motion->currentData().toInt());
    q.degrees = m_degrees->value();
    q.frames = m_frames->value();
    q.framesPerSecond = m_fps->value();
    q.render.size = QSize(m_width->value(), m_height->value());
    q.legend = m_legend->isEnabled() && m_legend->isChecked();
    return q;
}

}  // namespace tfd::app
