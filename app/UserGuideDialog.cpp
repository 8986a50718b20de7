#include "UserGuideDialog.h"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace tfd::app {

QString UserGuideDialog::guidePath() {
    // Installed: <prefix>/bin/tfdesigner beside <prefix>/share/doc/tfdesigner. A build tree has
    // no install layout: its sources' docs/ (TFD_DOCS_DIR) serve.
    const QStringList candidates{QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("../share/doc/tfdesigner/USER_GUIDE.md")),
                                 QStringLiteral(TFD_DOCS_DIR "/USER_GUIDE.md")};
    for (const QString& c : candidates)
        if (QFileInfo::exists(c)) return QFileInfo(c).canonicalFilePath();
    return {};
}

void UserGuideDialog::showBeside(QWidget* parent) {
    auto* dialog = new UserGuideDialog(parent);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
}

UserGuideDialog::UserGuideDialog(QWidget* parent) : QDialog(parent), m_browser(new QTextBrowser(this)) {
    setObjectName(QStringLiteral("userGuide"));
    setWindowTitle(tr("TF Designer User Guide"));
    m_browser->setObjectName(QStringLiteral("userGuideBrowser"));
    m_browser->setOpenExternalLinks(true);
    const QString path = guidePath();
    if (path.isEmpty())
        m_browser->setPlainText(
            tr("The user guide (USER_GUIDE.md) is not installed here: it is in the package's share/doc/tfdesigner "
               "folder, and in docs/ of the sources."));
    else
        m_browser->setSource(QUrl::fromLocalFile(path), QTextDocument::MarkdownResource);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_browser);
    layout->addWidget(buttons);
    resize(900, 800);
}

}  // namespace tfd::app
