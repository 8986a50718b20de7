#pragma once
// The CLI's output streams, shared by its command files (one buffered stream each).

#include <QString>
#include <QTextStream>

namespace cli {

inline QTextStream& out() {
    static QTextStream s(stdout);
    return s;
}
inline QTextStream& err() {
    static QTextStream s(stderr);
    return s;
}
// Output is English on purpose: scripts parse it, and it must not change with the locale.
inline QString text(const char* s) { return QString::fromUtf8(s); }

}  // namespace cli
