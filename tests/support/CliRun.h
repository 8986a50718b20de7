// Runs tfdesigner-cli (TFD_CLI, defined by the test's CMake) as a script would and keeps what it
// printed: for the shell's and the plugins' CLI tests.
#pragma once

#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace tfd::test {

struct CliRun {
    int code;
    QByteArray out, err;
};

inline CliRun cli(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(TFD_CLI), args);
    p.waitForFinished(120000);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

}  // namespace tfd::test
