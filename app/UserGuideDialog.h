#pragma once
// Help > User Guide: docs/USER_GUIDE.md, with its screenshots and links to the other guides, shown
// in the app (Qt renders the Markdown), from where the package installed it
// (share/doc/tfdesigner) or, in a build tree, from the sources. Not modal: the guide stays open
// beside the window while the user follows it.

#include <QDialog>

class QTextBrowser;

namespace tfd::app {

class UserGuideDialog : public QDialog {
    Q_OBJECT
public:
    explicit UserGuideDialog(QWidget* parent = nullptr);
    // The guide's file; empty when neither the installed nor the source copy is there.
    static QString guidePath();
    // Opens one, not modal, deleted when closed.
    static void showBeside(QWidget* parent);

private:
    QTextBrowser* m_browser;
};

}  // namespace tfd::app
