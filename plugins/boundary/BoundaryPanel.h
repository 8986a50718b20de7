#pragma once
// The boundary-emphasis panel: its parameters, the pictures that explain it (the v-g histogram
// with its arches and g(v); p(v) with the chosen boundary values) and "Generate TF", which puts a
// TF generated from the boundaries into the main view as one undoable edit.

#include "BoundaryEmphasis.h"
#include "tfd/PluginInterface.h"

#include <QWidget>

#include <random>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace tfd::boundary {

class BoundaryPlots : public QWidget {
public:
    explicit BoundaryPlots(QWidget* parent = nullptr);
    void setAnalysis(std::shared_ptr<const BoundaryAnalysis> analysis);
    QSize sizeHint() const override { return {420, 260}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::shared_ptr<const BoundaryAnalysis> m_analysis;
    QImage m_vg;  // the v-g histogram, log scale
};

class BoundaryPanel : public QWidget {
    Q_OBJECT
public:
    explicit BoundaryPanel(PluginContext& context, QWidget* parent = nullptr);
    void analyse();
    void generate();
    // A 2D TF (value x gradient magnitude) with one Kniss triangle per boundary: apex at its
    // value at zero gradient, its gradient band around the boundary's peak, as wide as the blur
    // (sigma) at each gradient, coloured like the 1D result. Built through the "tf2d" kind's
    // documented JSON, so it needs the 2D TF plugin (the button says so when it is missing).
    void make2d();
    std::shared_ptr<const BoundaryAnalysis> analysis() const { return m_analysis; }

signals:
    void analysed();

private:
    BoundaryParameters parameters() const;
    TfGenerationParameters generationParameters() const;
    void showAnalysis();
    QString materialName(double value) const;
    PluginContext& m_context;
    std::shared_ptr<const BoundaryAnalysis> m_analysis;
    std::mt19937_64 m_rng;
    BoundaryPlots* m_plots;
    QDoubleSpinBox* m_kernel;
    QDoubleSpinBox* m_gradientThreshold;
    QDoubleSpinBox* m_positionThreshold;
    QDoubleSpinBox* m_minOpacity;
    QDoubleSpinBox* m_maxOpacity;
    QDoubleSpinBox* m_width;
    QSpinBox* m_maxPoints;
    QSpinBox* m_seed;
    QComboBox* m_colours;
    QPushButton* m_generate;
    QPushButton* m_make2d;
    QLabel* m_status;
    QLabel* m_list;
    bool m_busy = false;
};

}  // namespace tfd::boundary
