#pragma once
// The two-level interface of the source system (thesis 4.3.2).
//
// Level 1: a gallery of thumbnails of the volume under different TFs. Boundary Emphasis fills it
// for coverage (every boundary alone, then pairs and triples, materials' bulk and boundaries'
// sides, in three opacity levels), groups the candidates by look and shows one tile per look with
// the count of near-duplicates folded into it; "More Like This" fills it with variations of one
// tile; Evolve keeps the picked parents and fills the rest with their children (crossover, M1-M4),
// grouped the same way. The generator is seeded: the same seed, data and actions give the same
// gallery.
//
// Level 2: a double-click (or Open) puts one tile's TF in the large view with the manual editor and
// the boundary panel in front and the gallery hidden; edits there change no tile. "Back to Gallery"
// returns; "Keep as New Tile" returns with the edited TF added to the gallery. Both levels are undo
// steps and leave nodes in the history tree.

#include "GalleryModel.h"
#include "ThumbnailGrid.h"

#include "BoundaryEmphasis.h"
#include "GalleryDesign.h"
#include "tfd/Document.h"
#include "tfd/PluginInterface.h"

#include <QJsonObject>
#include <QWidget>

#include <random>

class QAction;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QStackedWidget;

namespace tfd::genetic {

class GalleryPanel : public QWidget {
    Q_OBJECT
public:
    GalleryPanel(PluginContext& context, QWidget* parent = nullptr);

    void generate();
    void evolve();
    void moreLikeThis(int index);
    // The active TF becomes the gallery's one parent (a 2D TF: its children fill the gallery).
    void adoptCurrentTf();
    void openTile(int index);
    // Opens the tile and asks for its least visible range to be made visible (the Visibility
    // designer's search; nothing happens without that plugin).
    void revealTile(int index);
    void backToGallery(bool keepAsNewTile = false);
    void savePicksToHistory();

    const GalleryModel& model() const { return m_model; }
    int level() const { return m_model.level(); }
    int editingIndex() const { return m_model.indexOf(m_model.editing()); }
    std::vector<std::shared_ptr<const TransferFunction>> population() const;
    std::vector<QImage> thumbnails() const;
    ThumbnailGrid* grid() const { return m_grid; }
    quint32 seed() const;
    void setSeed(quint32 seed);
    void setCount(int count);
    void setPalette(const QString& name);  // "random", "tissue" or a colour map id
    void setThumbnailSize(int side);
    bool isBusy() const { return bool(m_assembly) || m_analysing || m_pendingThumbnails > 0; }

    QJsonObject saveState() const;
    void restoreState(const QJsonObject& state);

signals:
    void populationChanged();
    void thumbnailsReady();

private:
    void run(std::shared_ptr<genetic::GalleryAssembly> assembly, std::vector<QImage> reservedImages, QString message);
    void evolveWidgets(const std::vector<const GalleryTile*>& parents, int count, const QString& message);
    void advance(int generation);
    void finish();
    void withAnalysis(std::function<void(std::shared_ptr<const BoundaryAnalysis>)> next);
    void showTiles();
    void renderMissingThumbnails();
    void rerenderThumbnails();
    void applyLevel();
    void refreshButtons();
    void showTileMenu(int index, const QPoint& globalPos);
    TfGenerationParameters generation() const;
    ThumbnailOptions thumbnailOptions(int side) const;

    PluginContext& m_context;
    Document& m_doc;
    GalleryModel m_model;
    std::mt19937_64 m_rng;
    std::shared_ptr<const BoundaryAnalysis> m_analysis;
    std::shared_ptr<genetic::GalleryAssembly> m_assembly;  // a gallery being built
    std::vector<QImage> m_reservedImages;                  // its parents' thumbnails
    QString m_doneMessage;
    int m_generation = 0;  // results of an older request are dropped
    int m_pendingThumbnails = 0;
    bool m_analysing = false;

    QStackedWidget* m_stack;
    ThumbnailGrid* m_grid;
    QSpinBox* m_seed;
    QSpinBox* m_count;
    QComboBox* m_palette;
    QComboBox* m_tileSize;
    QComboBox* m_view;
    QPushButton* m_evolve;
    QPushButton* m_boundary;
    QPushButton* m_more;
    QPushButton* m_save;
    QPushButton* m_fromActive;
    QLabel* m_status;
    QLabel* m_levelLabel;
    QAction* m_backAction;
    QAction* m_keepAction;
};

}  // namespace tfd::genetic
