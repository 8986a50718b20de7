#pragma once
// What the tests that drive the whole main window share.
#include "MainWindow.h"

#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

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

// The window shown and exposed, with the session at `path` open.
inline bool showAndOpenSession(app::MainWindow& window, QSize size, const QString& path) {
    window.resize(size);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return false;
    QSignalSpy opened(&window, &app::MainWindow::volumeOpened);
    window.openSession(path);
    return opened.wait(30000);
}

// Shows and raises the dock a widget lives in (a plugin's panel: "dock_" + its id; the slices).
inline bool raiseDock(QWidget* inside) {
    for (QWidget* p = inside; p; p = p->parentWidget())
        if (auto* dock = qobject_cast<QDockWidget*>(p)) {
            dock->show();
            dock->raise();
            return true;
        }
    return false;
}
inline bool raisePluginDock(app::MainWindow& window, const QString& pluginId) {
    return raiseDock(window.findChild<QDockWidget*>(QStringLiteral("dock_") + pluginId));
}

// Whether two files hold the same bytes (a session saved twice).
inline bool sameBytes(const QString& a, const QString& b) {
    QFile fa(a), fb(b);
    return fa.open(QIODevice::ReadOnly) && fb.open(QIODevice::ReadOnly) && fa.readAll() == fb.readAll();
}

// Hovers the pointer over `widget` at `pos` by sending it the move event itself. QTest::mouseMove
// warps the X pointer instead, and under ctest -j tests share one Xvfb display: another test's
// window on top takes the event.
inline void hover(QWidget* widget, const QPoint& pos) {
    QMouseEvent move(QEvent::MouseMove, QPointF(pos), widget->mapToGlobal(QPointF(pos)), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(widget, &move);
}

// Answers the next file dialog with `path`, as a user typing it and pressing Open or Save (the
// static QFileDialog functions are modal: this runs from the event loop they spin).
inline void answerNextFileDialog(const QString& path) {
    auto* timer = new QTimer;
    timer->setInterval(50);
    QObject::connect(timer, &QTimer::timeout, timer, [timer, path] {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        dialog->selectFile(path);
        QMetaObject::invokeMethod(dialog, "accept");
        timer->deleteLater();
    });
    timer->start();
}

}  // namespace tfd::test
