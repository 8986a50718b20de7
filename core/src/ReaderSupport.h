#pragma once
// What the file readers share: their translation context, and the failure they throw internally
// (caught at each reader's entry and turned into the message the caller gets).

#include <QCoreApplication>
#include <QString>

namespace tfd::io {

// Context "tfd::io": what lupdate assigns to tr() calls in this namespace.
inline QString tr(const char* s) { return QCoreApplication::translate("tfd::io", s); }

struct Failure {
    QString message;
};

[[noreturn]] inline void fail(const QString& message) { throw Failure{message}; }

}  // namespace tfd::io
