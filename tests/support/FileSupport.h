#pragma once
// Whole files in and out, for tests that make their inputs and read what a program wrote.
#include <QByteArray>
#include <QFile>
#include <QString>

namespace tfd::test {

inline bool writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

inline QByteArray readFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace tfd::test
