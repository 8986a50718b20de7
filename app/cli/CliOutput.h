#pragma once
// The CLI's output streams, shared by its command files (one buffered stream each).

#include "tfd/JobRunner.h"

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

// Progress of long CLI work on stderr, a line per tenth (stdout stays for results). Ctrl+C stops
// the process, which is all the cancelling a command line needs.
class StderrProgress final : public tfd::JobControl {
public:
    explicit StderrProgress(QString what) : m_what(std::move(what)) {}
    void setProgress(double f) override {
        const int tenth = int(f * 10.0);
        if (tenth <= m_last) return;
        m_last = tenth;
        err() << m_what << ' ' << tenth * 10 << '%' << Qt::endl;
    }
    bool isCancelled() const override { return false; }

private:
    QString m_what;
    int m_last = -1;
};

}  // namespace cli
