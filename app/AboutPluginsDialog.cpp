#include "AboutPluginsDialog.h"

#include "tfd/PluginManager.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace tfd::app {

AboutPluginsDialog::AboutPluginsDialog(const PluginManager& plugins, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("About Plugins"));
    resize(900, 420);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Searched: %1").arg(plugins.searchPaths().join(QStringLiteral("; "))), this));
    auto* tree = new QTreeWidget(this);
    tree->setObjectName(QStringLiteral("pluginTree"));
    tree->setHeaderLabels({tr("Name"), tr("Version"), tr("Category"), tr("State"), tr("Description / reason"), tr("File")});
    tree->setRootIsDecorated(false);
    for (const PluginSpec& spec : plugins.plugins()) {
        const bool ok = spec.state == PluginSpec::State::Initialized;
        auto* item = new QTreeWidgetItem(tree, {spec.name.isEmpty() ? spec.id : spec.name, spec.version, spec.category,
                                                ok ? tr("Loaded") : tr("Failed"), ok ? spec.description : spec.error, spec.file});
        item->setToolTip(4, item->text(4));
        item->setToolTip(5, spec.file);
        if (!ok)
            for (int c = 0; c < item->columnCount(); ++c) item->setForeground(c, QColor(200, 60, 60));
    }
    if (plugins.plugins().empty()) new QTreeWidgetItem(tree, {tr("No plugins were found.")});
    tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(tree);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

}  // namespace tfd::app
