#pragma once
// Opening volumes by "source": a file path, or "sample:" / "sample:N" for the built-in phantom.
// The same entry point serves the app (on the job runner), the CLI and sessions.

#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <QCoreApplication>
#include <QStringList>

#include <memory>

namespace tfd {

struct TFCORE_EXPORT VolumeIO {
    Q_DECLARE_TR_FUNCTIONS(tfd::VolumeIO)

public:
    static QString sampleSource(int size = 0);  // "sample:" or "sample:N"
    static bool isSample(const QString& source);
    // Returns nullptr and sets *error to a message that names the file and the problem.
    static std::shared_ptr<Volume> open(const QString& source, JobControl& control, QString* error);
    // File-dialog filters for what open() reads.
    static QStringList nameFilters();
};

}  // namespace tfd
