#pragma once
// The CLI's import commands: info (every series and skipped file of a path) and convert.

#include <QString>
#include <QStringList>

namespace cli {

// The VolumeIO source for PATHs and the --series / --raw options; empty with *error on a bad option.
QString sourceFrom(const QStringList& paths, const QString& series, const QString& raw, QString* error);

int commandInfo(const QStringList& paths, const QString& series, const QString& raw, bool json, bool memory = false);
struct ConvertArguments {
    QString series;  // an index, or a list "0,2,5"
    bool all = false;
    int volume = -1;  // of a 4D series, only this volume
    QString raw, output;
};
int commandConvert(const QStringList& paths, const ConvertArguments& arguments);

}  // namespace cli
