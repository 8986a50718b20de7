#pragma once
// What the file readers share: their translation context, and the failure they throw internally
// (caught at each reader's entry by guarded() and turned into the message the caller gets).

#include <QCoreApplication>
#include <QString>

#include "MemoryCheck.h"
#include "tfd/Volume.h"

#include <memory>
#include <new>

namespace tfd::io {

// Context "tfd::io": what lupdate assigns to tr() calls in this namespace.
inline QString tr(const char* s) { return QCoreApplication::translate("tfd::io", s); }

struct Failure {
    QString message;
};

[[noreturn]] inline void fail(const QString& message) { throw Failure{message}; }

// Runs a reader's body and turns its failures into the message the caller gets: the reader's own
// (Failure), the memory check's, or plain exhaustion, each naming `path`.
template <class Body>
std::shared_ptr<Volume> guarded(const QString& path, QString* error, Body&& body) {
    try {
        return body();
    } catch (const Failure& f) {
        if (error) *error = f.message;
    } catch (const MemoryError& e) {
        if (error) *error = e.message;
    } catch (const std::bad_alloc&) {
        if (error) *error = tr("%1: not enough memory to hold the volume.").arg(path);
    }
    return nullptr;
}

}  // namespace tfd::io
