#include "CliHost.h"
#include "CliOutput.h"
#include "tfd/TfFormats.h"

#include "tfd/CpuRenderer.h"
#include "tfd/LabelMapIO.h"
#include "tfd/VolumeIO.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QPluginLoader>

namespace cli {

CliHost::CliHost(const QStringList& pluginPaths) : m_context(m_doc, m_jobs) {
    tfd::TfFormats::registerBuiltIns();  // plugins' commands read TF files through the SDK's registry
    if (!pluginPaths.isEmpty()) m_manager.setSearchPaths(pluginPaths);
}

CliHost::~CliHost() {
    m_jobs.cancelAll();
    m_jobs.waitForDone();
    m_manager.shutdownAll();
}

tfd::PluginManager& CliHost::plugins() {
    if (m_loaded) return m_manager;
    m_loaded = true;
    m_manager.loadAll(m_context);
    for (const tfd::PluginSpec* spec : m_manager.initialized()) {
        std::vector<std::shared_ptr<tfd::CliCommand>> provided;
        try {
            provided = spec->instance->cliCommands();
        } catch (const std::exception& e) {
            err() << text("Plugin %1 failed to list its commands: %2").arg(spec->id, QString::fromUtf8(e.what())) << Qt::endl;
        }
        for (auto& c : provided)
            if (c) m_commands.push_back({spec, std::move(c)});
    }
    return m_manager;
}

const std::vector<CliHost::Provided>& CliHost::commands() {
    plugins();
    return m_commands;
}

std::shared_ptr<tfd::CliCommand> CliHost::find(const QString& name) {
    for (const Provided& p : commands())
        if (p.command->name() == name) return p.command;
    return nullptr;
}

// The plugin file (where the CLI would look by default, or where it looked now) whose metadata
// lists `name` under `key` ("commands", "kinds"), read without loading the libraries; and why it
// does not provide it here. Empty when no plugin lists it.
QStringList CliHost::foldersToLookIn() {
    QStringList folders = tfd::PluginManager::defaultSearchPaths() + m_manager.searchPaths();
    folders.removeDuplicates();
    return folders;
}

QString CliHost::whoProvides(const QString& key, const QString& name, const QString& what) {
    plugins();
    const QStringList folders = foldersToLookIn();
    for (const QString& folder : folders) {
        for (const QFileInfo& file : QDir(folder).entryInfoList({QStringLiteral("*.so")}, QDir::Files, QDir::Name)) {
            const QJsonObject meta = QPluginLoader(file.absoluteFilePath()).metaData().value(QStringLiteral("MetaData")).toObject();
            if (!meta.value(key).toArray().contains(name)) continue;
            const QString plugin =
                text("\"%1\" (%2)").arg(meta.value(QStringLiteral("name")).toString(), meta.value(QStringLiteral("id")).toString());
            QString why = text("its folder %1 is not searched (plugin path: %2)").arg(folder, m_manager.searchPaths().join(QStringLiteral(", ")));
            for (const tfd::PluginSpec& spec : m_manager.plugins())
                if (QFileInfo(spec.file) == file)
                    why = spec.state == tfd::PluginSpec::State::Failed ? text("it failed to load: %1").arg(spec.error)
                                                                       : text("it is loaded but did not provide it");
            return text("%1 is provided by the plugin %2 (%3), which is not loaded: %4.").arg(what, plugin, file.absoluteFilePath(), why);
        }
    }
    return {};
}

QString CliHost::missingCommand(const QString& name) {
    QString provider = whoProvides(QStringLiteral("commands"), name, text("The command \"%1\"").arg(name));
    if (!provider.isEmpty()) return provider;
    return text("Unknown command \"%1\": it is not built in, and no plugin found in %2 provides it.")
        .arg(name, foldersToLookIn().join(QStringLiteral(", ")));
}

QString CliHost::missingKind(const QString& kind) {
    QString provider = whoProvides(QStringLiteral("kinds"), kind, text("The transfer function kind \"%1\"").arg(kind));
    if (!provider.isEmpty()) return provider;
    return text("The transfer function kind \"%1\" is provided by no plugin found in %2.").arg(kind, foldersToLookIn().join(QStringLiteral(", ")));
}

QTextStream& CliHost::out() { return cli::out(); }
QTextStream& CliHost::err() { return cli::err(); }

std::shared_ptr<const tfd::Volume> CliHost::openVolume(const QString& source) {
    const QString s = source.isEmpty() ? tfd::VolumeIO::sampleSource() : source;
    StderrProgress progress(text("opening"));
    QString error;
    std::shared_ptr<tfd::Volume> volume = tfd::VolumeIO::open(s, progress, &error);
    if (!volume) {
        err() << error << Qt::endl;
        return nullptr;
    }
    m_doc.setVolume(volume, s);
    return m_doc.volume();
}

std::vector<QImage> CliHost::renderThumbnails(const std::vector<std::shared_ptr<const tfd::TransferFunction>>& tfs,
                                              const tfd::ThumbnailOptions& options) {
    std::vector<QImage> images;
    const auto& volume = m_doc.volume();
    if (!volume) return images;
    tfd::ViewState view = m_doc.viewState();
    if (options.camera) view.camera = *options.camera;
    tfd::RenderOptions o = tfd::thumbnailOptions(*volume, options.size, options.shading);
    o.background = thumbnailBackground();
    for (const auto& tf : tfs) {
        QString why;
        if (tf) tf->prepare({volume, &m_doc.derived(), nullptr});
        QImage image;
        if (options.visibility) {
            // The same rays measure what the thumbnail shows (one pass).
            const tfd::Classification c = tf ? tf->classification({*volume, &m_doc.derived()}) : tfd::Classification::refused(QString());
            options.visibility->push_back(c.isDrawable() ? tfd::measureVisibility(*volume, c, view, o, nullptr, &image) : tfd::VisibilityHistogram());
            if (!c.isDrawable()) why = c.refusal();
        } else if (tf) {
            image = tfd::renderVolume(*volume, *tf, view, o, nullptr, &m_doc.derived(), &why);
        }
        if (image.isNull()) {
            if (!why.isEmpty()) err() << why << Qt::endl;
            image = QImage(options.size, QImage::Format_RGB32);
            image.fill(o.background);
        }
        images.push_back(std::move(image));
    }
    return images;
}

std::unique_ptr<tfd::TransferFunction> CliHost::readTransferFunction(const QString& path, QString* error) {
    tfd::TfReadOptions options;
    if (const auto& volume = m_doc.volume()) options.range = volume->primary().range();
    return tfd::TfFormats::read(path, options, error);
}

std::shared_ptr<const tfd::Volume> CliHost::readVolume(const QString& source, QString* error) {
    StderrProgress progress(text("opening"));
    return tfd::VolumeIO::open(source, progress, error);
}

bool CliHost::writeVolume(const tfd::Volume& volume, const QString& path, QString* error) { return tfd::VolumeIO::write(volume, path, error); }

std::shared_ptr<tfd::DerivedField> CliHost::readLabelMap(const QString& path, const tfd::Volume& image, tfd::JobControl& control, QString* error) {
    return tfd::labels::LabelMapIO::read(path, image, control, error);
}

bool CliHost::writeLabelMap(const tfd::DerivedField& labels, const tfd::Volume& image, const QString& path, QString* error) {
    return tfd::labels::LabelMapIO::write(labels, image, path, error);
}

bool CliHost::writeProbabilitySegmentation(const tfd::DerivedField& probability, const tfd::Volume& image, const QString& name, const QColor& colour,
                                           const QString& path, QString* error) {
    return tfd::labels::LabelMapIO::writeProbability(probability, image, name, colour, path, error);
}

QColor CliHost::thumbnailBackground() const { return m_context.thumbnailBackground(); }

std::unique_ptr<tfd::JobControl> CliHost::progress(const QString& label) { return std::make_unique<StderrProgress>(label); }

}  // namespace cli
