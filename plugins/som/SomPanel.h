#pragma once
// The SOM map designer's panel (thesis, chapter 5): choose the signature's attributes and weights,
// the map (grid or sphere) and the training steps; train in the background (signatures, two
// stages, RBF fit, reduction of every voxel); then design on the map with Gaussians, previewed
// live in the 3D view and committed as undoable edits of a map TF. The clipping plane's probe
// links both domains: hovering a voxel marks its map position, clicking it moves the Gaussian there.

#include "MapView.h"

#include "SomReduction.h"
#include "tfd/Document.h"
#include "tfd/InteractionState.h"
#include "tfd/PluginInterface.h"

#include <QJsonObject>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QFormLayout;
class QGroupBox;
class QVBoxLayout;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QToolButton;

namespace tfd::som {

class SomPanel : public QWidget {
    Q_OBJECT
public:
    SomPanel(PluginContext& context, QWidget* parent = nullptr);

    MapView* mapView() const { return m_mapView; }
    // Starts training with the panel's settings (as the Train button does); returns the job id.
    int train();
    bool isTrained() const { return m_model.map != nullptr && m_coords != nullptr; }
    const SomModel& model() const { return m_model; }
    std::shared_ptr<const MapCoordinates> coordinates() const { return m_coords; }
    // Commits the Gaussian under the mouse into the document's map TF (as Space does).
    void commitGaussian();
    MapColouring colouring() const;
    void setColouring(const MapColouring& colouring);

    QJsonObject saveState() const;
    void restoreState(const QJsonObject& state);

signals:
    void trainingFinished(bool ok);

private:
    struct Result {
        SomModel model;
        std::shared_ptr<MapCoordinates> coords;
        std::vector<std::uint32_t> histogram;
        bool coordinatesFromSession = false;  // found in the document's derived data: nothing reduced
    };
    void buildUi();
    QGroupBox* buildTrainingGroup();
    void addMapRow(QFormLayout* form, QWidget* parent);
    void addSignatureRows(QFormLayout* form, QWidget* parent);
    void addTrainingRows(QFormLayout* form, QWidget* parent);
    QGroupBox* buildDesignGroup();
    void addMapViewRows(QVBoxLayout* layout, QWidget* parent);
    void addColourRow(QVBoxLayout* layout, QWidget* parent);
    void addSliceRow(QVBoxLayout* layout, QWidget* parent);
    void addDesignButtons(QVBoxLayout* layout, QWidget* parent);
    void fillAttributes();
    SignatureParameters signatureFromUi() const;
    void adopt(Result result, bool startTf);
    static std::vector<std::uint32_t> histogramOf(const MapCoordinates& coords, int resolution);
    std::shared_ptr<const MapTransferFunction> currentMapTf() const;
    void updatePreview();
    void clearPreview();
    void onProbe();
    void onProbeClicked(const ProbeSample& sample);
    std::optional<QVector3D> mapPositionOfVoxel(const QVector3D& voxel) const;
    void refreshElementChoices();
    void applySliceColouring();

    PluginContext& m_context;
    SomModel m_model;
    std::shared_ptr<MapCoordinates> m_coords;
    int m_job = 0;

    QComboBox* m_mapKind = nullptr;
    QSpinBox* m_mapSize = nullptr;
    QTableWidget* m_attributes = nullptr;
    QSpinBox* m_radius = nullptr;
    QSpinBox* m_steps1 = nullptr;
    QSpinBox* m_steps2 = nullptr;
    QSpinBox* m_seed = nullptr;
    QCheckBox* m_background = nullptr;
    QDoubleSpinBox* m_backgroundThreshold = nullptr;
    QPushButton* m_trainButton = nullptr;
    QLabel* m_status = nullptr;
    QComboBox* m_layer = nullptr;
    QComboBox* m_elements[3] = {nullptr, nullptr, nullptr};
    QComboBox* m_colourSource = nullptr;
    QComboBox* m_colourMap = nullptr;
    QToolButton* m_colourButton = nullptr;
    QColor m_colour{230, 200, 160};
    QCheckBox* m_sliceColour = nullptr;
    QDoubleSpinBox* m_sliceOpacity = nullptr;
    QPushButton* m_commitButton = nullptr;
    QPushButton* m_clearButton = nullptr;
    MapView* m_mapView = nullptr;
};

}  // namespace tfd::som
