#pragma once
// The CLI as a host of plugins: it loads them as the app does (the bundled folder,
// TFDESIGNER_PLUGIN_PATH and the user's folder, or only the folders given with --plugin-path),
// so their TF kinds read and render and their commands run. It is the CliContext those commands
// get: a document for the volume they open, synchronous thumbnails through the CPU reference
// renderer, and progress on stderr.

#include "tfd/Document.h"
#include "tfd/HostContext.h"
#include "tfd/JobRunner.h"
#include "tfd/PluginInterface.h"
#include "tfd/PluginManager.h"

#include <memory>
#include <vector>

namespace cli {

class CliHost final : public tfd::CliContext {
public:
    // `pluginPaths` empty: the default search paths.
    explicit CliHost(const QStringList& pluginPaths);
    ~CliHost() override;

    // Loads and initializes the plugins (once).
    tfd::PluginManager& plugins();

    struct Provided {
        const tfd::PluginSpec* plugin = nullptr;
        std::shared_ptr<tfd::CliCommand> command;
    };
    // Every loaded plugin's commands, in load order.
    const std::vector<Provided>& commands();
    std::shared_ptr<tfd::CliCommand> find(const QString& name);
    // Why no loaded plugin provides `name`: which plugin's metadata names it (found in the
    // folders searched or the default ones) and why that plugin is not loaded; or that none does.
    QString missingCommand(const QString& name);
    // The same for a TF kind a file names and no loaded plugin registered (the metadata's "kinds").
    QString missingKind(const QString& kind);

    QTextStream& out() override;
    QTextStream& err() override;
    std::shared_ptr<const tfd::Volume> openVolume(const QString& source) override;
    tfd::Document& document() override { return m_doc; }
    std::vector<QImage> renderThumbnails(const std::vector<std::shared_ptr<const tfd::TransferFunction>>& tfs,
                                         const tfd::ThumbnailOptions& options) override;
    QColor thumbnailBackground() const override;
    std::unique_ptr<tfd::JobControl> progress(const QString& label) override;
    tfd::VisibilityEvaluator visibilityEvaluator(const tfd::VisibilityOptions& options) override { return m_context.visibilityEvaluator(options); }
    std::unique_ptr<tfd::TransferFunction> readTransferFunction(const QString& path, QString* error) override;
    std::shared_ptr<const tfd::Volume> readVolume(const QString& source, QString* error) override;
    bool writeVolume(const tfd::Volume& volume, const QString& path, QString* error) override;
    std::shared_ptr<tfd::DerivedField> readLabelMap(const QString& path, const tfd::Volume& image, tfd::JobControl& control, QString* error) override;
    bool writeLabelMap(const tfd::DerivedField& labels, const tfd::Volume& image, const QString& path, QString* error) override;
    bool writeProbabilitySegmentation(const tfd::DerivedField& probability, const tfd::Volume& image, const QString& name, const QColor& colour,
                                      const QString& path, QString* error) override;

private:
    QStringList foldersToLookIn();  // where the CLI looks by default and where it looked now
    QString whoProvides(const QString& key, const QString& name, const QString& what);
    tfd::Document m_doc;
    tfd::JobRunner m_jobs;
    tfd::HostContext m_context;
    tfd::PluginManager m_manager;
    bool m_loaded = false;
    std::vector<Provided> m_commands;
};

}  // namespace cli
