// Writes the synthetic DICOM cases (or a large CT series) for scripts and benchmarks.
#include "SyntheticDicom.h"

#include <QCoreApplication>
#include <QTextStream>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    QTextStream err(stderr);
    QString error;
    if (args.size() == 6 && args[1] == QLatin1String("--ct")) {
        if (!synthetic::writeLargeCt(args[5], args[2].toInt(), args[3].toInt(), args[4].toInt(), &error)) {
            err << error << Qt::endl;
            return 1;
        }
        return 0;
    }
    if (args.size() != 2) {
        err << "usage: tfd_make_dicom OUT | tfd_make_dicom --ct COLUMNS ROWS SLICES OUT" << Qt::endl;
        return 2;
    }
    const QStringList names = synthetic::writeAll(args[1], &error);
    if (names.isEmpty()) {
        err << error << Qt::endl;
        return 1;
    }
    QTextStream(stdout) << names.join(QLatin1Char('\n')) << Qt::endl;
    return 0;
}
