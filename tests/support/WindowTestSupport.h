#pragma once
// What the tests that drive the whole main window share.
#include "MainWindow.h"

#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>

namespace tfd::test {

// Opens `source` (the sample by default) in the window and waits until it is shown.
inline bool openAndWait(app::MainWindow& window, const QString& source) {
    QSignalSpy opened(&window, &app::MainWindow::volumeOpened);
    window.openSource(source);
    return opened.wait(30000);
}

// The window resized, shown and exposed, with `source` open.
inline bool showAndOpen(app::MainWindow& window, QSize size, const QString& source) {
    window.resize(size);
    window.show();
    return QTest::qWaitForWindowExposed(&window) && openAndWait(window, source);
}

// Hovers the pointer over `widget` at `pos` by sending it the move event itself. QTest::mouseMove
// warps the X pointer instead, and under ctest -j tests share one Xvfb display: another test's
// window on top takes the event.
inline void hover(QWidget* widget, const QPoint& pos) {
    QMouseEvent move(QEvent::MouseMove, QPointF(pos), widget->mapToGlobal(QPointF(pos)), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(widget, &move);
}

}  // namespace tfd::test
