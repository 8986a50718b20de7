// tfdesigner: the desktop application. With no argument it opens the built-in sample phantom;
// otherwise the volume or session named on the command line.

#include "MainWindow.h"
#include "Translations.h"
#include "VolumeView.h"

#include "tfd/Version.h"
#include "tfd/VolumeIO.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QTimer>

#include <cstdio>

int main(int argc, char** argv) {
    tfd::app::VolumeView::requestSurfaceFormat();

    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("TFDesigner"));
    QApplication::setApplicationName(QStringLiteral("tfdesigner"));
    QApplication::setApplicationDisplayName(QStringLiteral("TF Designer"));
    QApplication::setApplicationVersion(QStringLiteral(TFD_VERSION_STRING));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/tfdesigner/icons/tfdesigner.svg")));
    tfd::app::Translations::install(app);

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "Design transfer functions for direct volume rendering."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        QStringLiteral("paths"),
        QApplication::translate(
            "main", "Volume, DICOM folder or session (.tfds) to open (several volumes: one multi-field volume); the sample when omitted."));
    QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                  QApplication::translate("main",
                                                          "Save a picture of the window to <file> once the volume is shown, then quit "
                                                          "(exit status 3 when the view cannot draw the transfer function)."),
                                  QStringLiteral("file"));
    parser.addOption(screenshot);
    QCommandLineOption pluginPath(QStringLiteral("plugin-path"),
                                  QApplication::translate("main",
                                                          "Load plugins from <folder> only (repeatable) instead of the bundled, "
                                                          "TFDESIGNER_PLUGIN_PATH and user folders."),
                                  QStringLiteral("folder"));
    parser.addOption(pluginPath);
    QCommandLineOption memoryReport(QStringLiteral("memory-report"),
                                    QApplication::translate("main",
                                                            "With --screenshot: write the memory account (Help > Memory) and the peak "
                                                            "resident size to <file> as JSON before quitting."),
                                    QStringLiteral("file"));
    parser.addOption(memoryReport);
    parser.process(app);

    tfd::app::MainWindow window(parser.values(pluginPath));
    window.show();
    const QStringList paths = parser.positionalArguments();
    const QString path = paths.value(0);
    // A scripted run (--screenshot) never stops at a question: recovery waits for the next
    // interactive start, and its file is left as it is; a DICOM folder opens its largest series
    // instead of showing the browser.
    if (parser.isSet(screenshot) || !window.offerRecovery()) {
        if (paths.isEmpty())
            window.openSource(tfd::VolumeIO::sampleSource());
        else if (path.endsWith(QLatin1String(".tfds")))
            window.openSession(path);
        else if (parser.isSet(screenshot))
            window.openSource(paths.size() > 1 ? tfd::VolumeIO::fieldsSource(paths) : path);
        else
            window.openPaths(paths);
    }

    if (parser.isSet(screenshot)) {
        const QString file = parser.value(screenshot);
        const QString report = parser.value(memoryReport);
        // Once the background work the opening set off (the gallery, the analyses) is done, or
        // after a minute at most, with a second for the views to settle.
        auto grab = [&window, file, report](int code) {
            auto* poll = new QTimer(&window);
            auto* waited = new QElapsedTimer;
            waited->start();
            QObject::connect(poll, &QTimer::timeout, &window, [&window, file, report, code, poll, waited] {
                if (window.jobs().activeCount() > 0 && waited->elapsed() < 60000) return;
                poll->stop();
                delete waited;
                QTimer::singleShot(1000, &window, [&window, file, report, code] {
                    bool ok = window.grab().save(file);
                    if (!report.isEmpty()) {
                        QFile out(report);
                        ok = ok && out.open(QIODevice::WriteOnly) && out.write(QJsonDocument(window.memoryAccount().toJson()).toJson()) > 0;
                    }
                    // A picture of a TF the view cannot draw is not what was asked for: say why.
                    const QString drawError = window.view()->drawError();
                    if (!drawError.isEmpty()) fprintf(stderr, "tfdesigner: %s\n", qPrintable(drawError));
                    QApplication::exit(!ok ? 1 : !drawError.isEmpty() ? 3 : code);
                });
            });
            QTimer::singleShot(1500, poll, [poll] { poll->start(200); });
        };
        QObject::connect(&window, &tfd::app::MainWindow::volumeOpened, &window, [grab] { grab(0); });
        QObject::connect(&window, &tfd::app::MainWindow::openFailed, &window, [grab] { grab(2); });
    }
    return app.exec();
}
