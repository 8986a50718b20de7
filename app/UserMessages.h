#pragma once
// How the shell's controllers speak to the user without knowing the window: a status-bar line,
// a non-modal error, and a notice over the 3D view that stays until dismissed. MainWindow
// implements it; the controllers (VolumeOpener, SessionController, Exporter) take it.

#include <QString>

namespace tfd::app {

class UserMessages {
public:
    virtual ~UserMessages() = default;
    virtual void showStatus(const QString& text, int timeoutMs = 0) = 0;
    // Never modal: an error must not block the event loop (or a test driving the window).
    virtual void showError(const QString& title, const QString& text) = 0;
    virtual void showNotice(const QString& text) = 0;
};

}  // namespace tfd::app
