#pragma once
// What the tests that drive the whole main window share.
#include "MainWindow.h"

#include <QSignalSpy>

namespace tfd::test {

// Opens `source` (the sample by default) in the window and waits until it is shown.
inline bool openAndWait(app::MainWindow& window, const QString& source) {
    QSignalSpy opened(&window, &app::MainWindow::volumeOpened);
    window.openSource(source);
    return opened.wait(30000);
}

}  // namespace tfd::test
