#include "tfd/PluginInterface.h"

#include "tfd/DerivedData.h"

#include <QCoreApplication>

namespace tfd {

// The interfaces' destructors, here so that their vtables live in the SDK.
RenderServices::~RenderServices() = default;
PluginContext::~PluginContext() = default;
WorkspaceServices::~WorkspaceServices() = default;
CliContext::~CliContext() = default;
CliCommand::~CliCommand() = default;
TFDesignerPlugin::~TFDesignerPlugin() = default;

namespace {
QString noLabelFiles(const QString& path) {
    return QCoreApplication::translate("tfd::PluginContext", "%1: this host does not read or write label maps.").arg(path);
}
}  // namespace

// Hosts with files (the shell's context, the CLI's) read label maps with the import library;
// others (a test's bare context) refuse, naming the file.
std::shared_ptr<DerivedField> PluginContext::readLabelMap(const QString& path, const Volume&, JobControl&, QString* error) {
    if (error) *error = noLabelFiles(path);
    return nullptr;
}

bool PluginContext::writeLabelMap(const DerivedField&, const Volume&, const QString& path, QString* error) {
    if (error) *error = noLabelFiles(path);
    return false;
}

std::shared_ptr<DerivedField> CliContext::readLabelMap(const QString& path, const Volume&, JobControl&, QString* error) {
    if (error) *error = noLabelFiles(path);
    return nullptr;
}

bool CliContext::writeLabelMap(const DerivedField&, const Volume&, const QString& path, QString* error) {
    if (error) *error = noLabelFiles(path);
    return false;
}

bool PluginContext::writeProbabilitySegmentation(const DerivedField&, const Volume&, const QString&, const QColor&, const QString& path,
                                                 QString* error) {
    if (error) *error = noLabelFiles(path);
    return false;
}

bool CliContext::writeProbabilitySegmentation(const DerivedField&, const Volume&, const QString&, const QColor&, const QString& path,
                                              QString* error) {
    if (error) *error = noLabelFiles(path);
    return false;
}

}  // namespace tfd
