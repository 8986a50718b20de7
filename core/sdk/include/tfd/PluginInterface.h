#pragma once
/// @file
/// The plugin contract of TF Designer. A plugin is a Qt plugin whose root object implements
/// TFDesignerPlugin and whose metadata JSON (read before the library is loaded) holds
///   { "id", "name", "version", "compatVersion", "description", "category" }
/// and optionally "dockArea" ("left", "right" or "bottom") for where its panel docks first,
/// "commands" (the names of the tfdesigner-cli commands it provides, so the CLI can say which
/// plugin a missing command needs) and "kinds" (the TF kinds it registers).
/// Plugins see only this SDK: the context hands them the document, the undo stack, a background
/// job runner, the interaction state, renderer and workspace services; they never reach into the
/// shell. A plugin registers its TF kinds in initialize() (TransferFunction::registerKind); the
/// host unregisters them when it unloads the plugin.

#include "tfd/ViewState.h"
#include "tfd/Visibility.h"
#include "tfd/tfcore_export.h"

#include <QColor>
#include <QImage>
#include <QJsonObject>
#include <QList>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QTextStream>
#include <QtPlugin>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QAction;
class QUndoStack;
class QWidget;

namespace tfd {

class DerivedField;
class Document;
class InteractionState;
class JobControl;
class JobRunner;
class TransferFunction;
class Volume;

// How thumbnails are drawn: shaded and pre-integrated (simplified pre-integration: one table per
// TF, built in microseconds), so thin opacity peaks do not speckle.
struct ThumbnailOptions {
    QSize size{128, 128};
    std::optional<Camera> camera;  // the 3D view's camera when not given
    bool shading = true;
    // When set, the renderer also measures each TF's visibility histogram (Visibility.h) over the
    // thumbnail's rays and puts them here, one per TF in order (empty where it cannot): the
    // gallery's previews know what they show at the cost of about one more thumbnail pass.
    std::shared_ptr<std::vector<VisibilityHistogram>> visibility;
};

// Rendering that plugins may ask of the application's renderer.
class TFCORE_EXPORT RenderServices {
public:
    virtual ~RenderServices();
    // Renders the document's volume once per TF without touching the main view, and calls `done`
    // on the GUI thread with one image per TF, in order. Returns a request id.
    virtual int renderThumbnails(std::vector<std::shared_ptr<const TransferFunction>> tfs, const ThumbnailOptions& options,
                                 std::function<void(std::vector<QImage>)> done) = 0;
    int renderThumbnails(std::vector<std::shared_ptr<const TransferFunction>> tfs, QSize size, std::function<void(std::vector<QImage>)> done) {
        ThumbnailOptions options;
        options.size = size;
        return renderThumbnails(std::move(tfs), options, std::move(done));
    }
    // A picture of the main view as it is now (for history snapshots).
    virtual QImage snapshot(QSize size) = 0;
    // What thumbnails show where the rays hit nothing (a designer comparing looks subtracts it).
    virtual QColor thumbnailBackground() const = 0;
    // Measures the visibility (Visibility.h) of any TF over the document's volume as the main view
    // sees it now (its camera unless the options give one, its cut), with the CPU reference at the
    // options' size. The evaluator is thread-safe and keeps what it needs: searches over TFs run it
    // on the job runner. (The main view's own histogram, after each full frame, is the interaction
    // state's viewVisibility().)
    virtual VisibilityEvaluator visibilityEvaluator(const VisibilityOptions& options) = 0;
};

// The shell's layout, as a designer may ask it to change (level 2 of the gallery puts one TF in
// the large view with the editors in front, the gallery hidden). Hosts without a window (the
// CLI, tests) do nothing.
class TFCORE_EXPORT WorkspaceServices {
public:
    virtual ~WorkspaceServices();
    // Brings the panels of the plugins `front` (by id) forward and hides those of `hidden` with
    // whatever shares their place, so the 3D view takes it; the layout from before the first call
    // is kept for restoreLayout().
    virtual void focusPanels(const QStringList& front, const QStringList& hidden) = 0;
    virtual void restoreLayout() = 0;
    // A bar over the 3D view with a message and a button per action; an empty message hides it.
    virtual void showBanner(const QString& message, const QList<QAction*>& actions) = 0;
};

class TFCORE_EXPORT PluginContext {
public:
    virtual ~PluginContext();
    virtual Document& document() = 0;
    virtual QUndoStack& undoStack() = 0;
    virtual JobRunner& jobs() = 0;
    virtual RenderServices& renderer() = 0;
    virtual void showStatusMessage(const QString& message, int timeoutMs = 4000) = 0;
    virtual WorkspaceServices& workspace() = 0;
    /// Probe, preview TF, slice colouring, dragging: what the user is doing now.
    virtual InteractionState& interaction() = 0;
    /// Reads a label map (LabelMap.h: a .seg.nrrd, a NIfTI or NRRD of integer labels) onto
    /// `image`'s grid, as `render --labels` does; null with the problem, naming the file, in
    /// `error`. Slow for clinical sizes: call it on the job runner. Hosts without files say so.
    virtual std::shared_ptr<DerivedField> readLabelMap(const QString& path, const Volume& image, JobControl& control, QString* error);
    /// Writes a label map on `image`'s grid (a .seg.nrrd with its segments' names and colours).
    virtual bool writeLabelMap(const DerivedField& labels, const Volume& image, const QString& path, QString* error);
    /// Writes a probability on `image`'s grid ([0, 1]) as a fractional DICOM Segmentation (a .dcm
    /// path) of one segment named `name` in `colour`.
    virtual bool writeProbabilitySegmentation(const DerivedField& probability, const Volume& image, const QString& name, const QColor& colour,
                                              const QString& path, QString* error);
};

/// What a plugin's CLI command may use: output streams, the volume it opens, the document that
/// holds it, synchronous thumbnails (the CPU reference renderer) and progress on stderr.
class TFCORE_EXPORT CliContext {
public:
    virtual ~CliContext();
    virtual QTextStream& out() = 0;
    virtual QTextStream& err() = 0;
    /// Opens a volume source as the CLI's other commands take it (a file, a DICOM folder or
    /// DICOMDIR, "sample:"; the built-in sample when empty) and makes it the document's volume.
    /// nullptr, with the problem printed on err(), when it cannot be opened.
    virtual std::shared_ptr<const Volume> openVolume(const QString& source) = 0;
    virtual Document& document() = 0;
    /// Draws each TF over the document's volume with the thumbnail settings, now.
    virtual std::vector<QImage> renderThumbnails(const std::vector<std::shared_ptr<const TransferFunction>>& tfs,
                                                 const ThumbnailOptions& options) = 0;
    virtual QColor thumbnailBackground() const = 0;
    /// A progress reporter for a long step, printed on err() with `label`.
    virtual std::unique_ptr<JobControl> progress(const QString& label) = 0;
    /// Visibility of any TF over the document's volume and view, as RenderServices gives it.
    virtual VisibilityEvaluator visibilityEvaluator(const VisibilityOptions& options) = 0;
    /// Reads a TF file in any format the host and the loaded plugins know, as `render --tf` does
    /// (the document's volume's range for formats without data units); null with the problem,
    /// naming the file, in `error`.
    virtual std::unique_ptr<TransferFunction> readTransferFunction(const QString& path, QString* error) = 0;
    /// Reads a volume (a mask, a label map, a second scan) in any format openVolume() takes, without
    /// making it the document's; null with the problem, naming the file, in `error`.
    virtual std::shared_ptr<const Volume> readVolume(const QString& source, QString* error) = 0;
    /// Writes a volume as the host's exporters do, the format by the suffix (.nrrd, .nhdr, .mha,
    /// .mhd, .nii, .nii.gz); false with the problem, naming the file, in `error`.
    virtual bool writeVolume(const Volume& volume, const QString& path, QString* error) = 0;
    /// As PluginContext::readLabelMap, writeLabelMap and writeProbabilitySegmentation.
    virtual std::shared_ptr<DerivedField> readLabelMap(const QString& path, const Volume& image, JobControl& control, QString* error);
    virtual bool writeLabelMap(const DerivedField& labels, const Volume& image, const QString& path, QString* error);
    virtual bool writeProbabilitySegmentation(const DerivedField& probability, const Volume& image, const QString& name, const QColor& colour,
                                              const QString& path, QString* error);
};

/// A command of tfdesigner-cli that a plugin provides: `tfdesigner-cli NAME ARGUMENTS...`.
class TFCORE_EXPORT CliCommand {
public:
    virtual ~CliCommand();
    /// The word after tfdesigner-cli ("boundary", "som").
    virtual QString name() const = 0;
    /// Usage lines for --help ("boundary [PATH] [--json]"), and one line saying what it does.
    virtual QString synopsis() const = 0;
    virtual QString summary() const = 0;
    /// Runs with the arguments after the name. Returns the exit status: 0 done, 1 failed (the
    /// problem printed), 2 wrong usage.
    virtual int run(const QStringList& arguments, CliContext& context) = 0;
};

class TFCORE_EXPORT TFDesignerPlugin {
public:
    virtual ~TFDesignerPlugin();
    // Called once after loading. Throw std::exception to refuse: the plugin manager reports the
    // message and the shell goes on without the plugin.
    virtual void initialize(PluginContext& context) = 0;
    // The plugin's panel, shown in a dock of its own; nullptr for none. Called after initialize.
    virtual QWidget* createPanel(QWidget* parent) = 0;
    // Title of the panel's dock (translated).
    virtual QString panelTitle() const = 0;
    virtual void shutdown() {}
    // What the plugin wants kept in a session (designer settings, seeds, maps); handed back by
    // restoreState() when the session is opened. Empty by default.
    virtual QJsonObject saveState() const { return {}; }
    virtual void restoreState(const QJsonObject& state) { Q_UNUSED(state); }
    /// The tfdesigner-cli commands it provides (called after initialize; no widgets exist then).
    virtual std::vector<std::shared_ptr<CliCommand>> cliCommands() { return {}; }
};

/// The SDK version plugins are built against; its major.minor is part of the interface id.
inline constexpr int kPluginApiMajor = 4;  // 4: several clipping planes and the crop box in ViewState
inline constexpr int kPluginApiMinor = 5;  // 4.1: visibility histograms (evaluators, the view's in the interaction state)
                                           // 4.2: painting on the slices and label overlays (InteractionState),
                                           //      CliContext::readVolume and writeVolume
                                           // 4.3: label maps (LabelMap.h, the LabelMap classification,
                                           //      readLabelMap and writeLabelMap)
                                           // 4.4: writeProbabilitySegmentation (fractional DICOM SEG)
                                           // 4.5: features::restateRanges (saved ranges for another volume),
                                           //      label overlays in layers (setLabelOverlay(owner, ...))

}  // namespace tfd

#define TFDesignerPlugin_iid "org.tfdesigner.TFDesignerPlugin/4.5"
Q_DECLARE_INTERFACE(tfd::TFDesignerPlugin, TFDesignerPlugin_iid)
