// Import speed and memory against the field's tools, measured in the same run:
//   (1) a 512 x 512 x 400 16-bit CT series (file names shuffled, 12 bits stored, intercept -1024),
//       written once with DCMTK into build/bench-data: our scan + sort + decode + rescale in a
//       fresh process (time and peak RSS) against `dcm2niix -z n` converting it;
//   (2) a 256^3 int16 gzip NRRD: our reader in a fresh process against `teem-unu save` reading
//       it (to raw on /dev/null).
// Each figure is the median of 5 alternating runs after one warm-up of each (page cache warm).
// Usage: tfd_bench_import [--slices N] | tfd_bench_import --load SOURCE (the child process)
#include "../tests/data/SyntheticDicom.h"

#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTextStream>

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <fcntl.h>
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

using namespace tfd;

namespace {

QTextStream& out() {
    static QTextStream s(stdout);
    return s;
}

// The child: open, report milliseconds and peak resident memory, exit.
int loadAndReport(const QString& source) {
    QElapsedTimer timer;
    timer.start();
    NullJobControl control;
    QString error;
    auto volume = VolumeIO::open(source, control, &error);
    const double ms = double(timer.nsecsElapsed()) * 1e-6;
    if (!volume) {
        QTextStream(stderr) << error << Qt::endl;
        return 1;
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("%.1f %.1f %zu\n", ms, double(usage.ru_maxrss) / 1024.0, volume->primary().byteSize());
    return 0;
}

struct Run {
    double ms = 0, peakMb = 0, volumeMb = 0;
};

double wallMs(const QString& program, const QStringList& args, QString* output = nullptr) {
    QProcess p;
    p.setProcessChannelMode(QProcess::SeparateChannels);
    QElapsedTimer t;
    t.start();
    p.start(program, args);
    p.waitForFinished(-1);
    const double ms = double(t.nsecsElapsed()) * 1e-6;
    if (output) *output = QString::fromUtf8(p.readAllStandardOutput());
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        QTextStream(stderr) << program << " " << args.join(' ') << " failed: " << p.readAllStandardError() << Qt::endl;
        return -1;
    }
    return ms;
}

Run ours(const QString& self, const QString& source) {
    QString text;
    Run r;
    const double wall = wallMs(self, {QStringLiteral("--load"), source}, &text);
    const QStringList parts = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (wall < 0 || parts.size() < 3) return r;
    r.ms = wall;  // the whole process, as the peers are timed
    r.peakMb = parts[1].toDouble();
    r.volumeMb = parts[2].toDouble() / (1024.0 * 1024.0);
    return r;
}

// Another program's wall time and peak resident memory (wait4), for peers that report neither.
Run spawned(const QString& program, const QStringList& args) {
    std::vector<QByteArray> storage{QFile::encodeName(program)};
    for (const QString& a : args) storage.push_back(QFile::encodeName(a));
    std::vector<char*> argv;
    for (auto& b : storage) argv.push_back(b.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    QElapsedTimer t;
    t.start();
    pid_t pid = 0;
    Run r;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) return r;
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    posix_spawn_file_actions_destroy(&actions);
    r.ms = double(t.nsecsElapsed()) * 1e-6;
    r.peakMb = double(usage.ru_maxrss) / 1024.0;
    return r;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() == 3 && args[1] == QLatin1String("--load")) return loadAndReport(args[2]);
    int slices = 400;
    if (const int i = int(args.indexOf(QStringLiteral("--slices"))); i > 0 && i + 1 < args.size()) slices = args[i + 1].toInt();
    const QString self = QCoreApplication::applicationFilePath();
    const QString data = QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("../bench-data"));
    const QString ct = QDir(data).filePath(QStringLiteral("ct_512x512x%1").arg(slices));
    if (!QFileInfo::exists(QDir(ct).filePath(QStringLiteral(".complete")))) {
        out() << "writing the benchmark CT series (" << slices << " slices) into " << ct << Qt::endl;
        QDir(ct).removeRecursively();
        QString error;
        if (!synthetic::writeLargeCt(ct, 512, 512, slices, &error)) {
            QTextStream(stderr) << error << Qt::endl;
            return 1;
        }
        QFile marker(QDir(ct).filePath(QStringLiteral(".complete")));
        marker.open(QIODevice::WriteOnly);
    }
    const QString nrrd = QDir(data).filePath(QStringLiteral("volume_256_int16_gzip.nrrd"));
    if (!QFileInfo::exists(nrrd)) {
        // The phantom with noise, so that gzip has real work (a smooth phantom compresses 100:1).
        auto volume = SamplePhantom::create(256);
        auto noisy = std::make_shared<Volume>(volume->dimensions());
        ScalarField& f = noisy->addField(QStringLiteral("density"), ScalarType::Int16);
        std::mt19937 rng(1);
        std::normal_distribution<double> noise(0.0, 20.0);
        const auto& src = volume->primary();
        const ValueRange range = src.range();
        for (std::size_t i = 0; i < f.voxelCount(); ++i)
            f.as<std::int16_t>()[i] = std::int16_t(
                std::clamp((src.value(i) - range.min) / range.span() * 3000.0 - 1000.0 + noise(rng), -32768.0, 32767.0));
        QString error;
        if (!VolumeIO::write(*noisy, nrrd, &error)) {
            QTextStream(stderr) << error << Qt::endl;
            return 1;
        }
    }
    const QString dcm2niix = QStandardPaths::findExecutable(QStringLiteral("dcm2niix"));
    const QString unu = QStandardPaths::findExecutable(QStringLiteral("teem-unu"));
    QTemporaryDir niiOut;
    const QStringList dcm2niixArgs = {QStringLiteral("-z"), QStringLiteral("n"),  QStringLiteral("-b"),
                                      QStringLiteral("n"),  QStringLiteral("-f"), QStringLiteral("ct"),
                                      QStringLiteral("-o"), niiOut.path(),        ct};
    const QStringList unuArgs = {QStringLiteral("save"), QStringLiteral("-i"),   nrrd,
                                 QStringLiteral("-f"),   QStringLiteral("nrrd"), QStringLiteral("-e"),
                                 QStringLiteral("raw"),  QStringLiteral("-o"),   QStringLiteral("/dev/null")};
    // Warm-up: every file in the page cache for every tool.
    ours(self, ct);
    ours(self, nrrd);
    if (!dcm2niix.isEmpty()) wallMs(dcm2niix, dcm2niixArgs);
    if (!unu.isEmpty()) wallMs(unu, unuArgs);
    std::vector<double> oursCt, peaks, theirsCt, oursNrrd, theirsNrrd;
    double volumeMb = 0;
    for (int i = 0; i < 5; ++i) {
        const Run r = ours(self, ct);
        oursCt.push_back(r.ms);
        peaks.push_back(r.peakMb);
        volumeMb = r.volumeMb;
        if (!dcm2niix.isEmpty()) {
            QDir(niiOut.path()).removeRecursively();
            QDir().mkpath(niiOut.path());
            theirsCt.push_back(wallMs(dcm2niix, dcm2niixArgs));
        }
        oursNrrd.push_back(ours(self, nrrd).ms);
        if (!unu.isEmpty()) theirsNrrd.push_back(wallMs(unu, unuArgs));
    }
    const double limitMb = 1.3 * volumeMb + 100.0;
    out() << QStringLiteral("DICOM CT 512x512x%1 (%2 files): ours %3 ms, dcm2niix %4 ms, ratio %5 (target <= 1.5)")
                 .arg(slices)
                 .arg(slices)
                 .arg(median(oursCt), 0, 'f', 0)
                 .arg(median(theirsCt), 0, 'f', 0)
                 .arg(theirsCt.empty() ? 0.0 : median(oursCt) / median(theirsCt), 0, 'f', 2)
          << Qt::endl;
    out() << QStringLiteral("  peak memory %1 MB for a %2 MB volume; limit 1.3 x volume + 100 MB = %3 MB (%4)")
                 .arg(median(peaks), 0, 'f', 0)
                 .arg(volumeMb, 0, 'f', 0)
                 .arg(limitMb, 0, 'f', 0)
                 .arg(median(peaks) <= limitMb ? QStringLiteral("met") : QStringLiteral("missed"))
          << Qt::endl;
    // Gantry tilt (issue 14): 16.5 degrees, every slice sheared back onto a grid grown to hold it;
    // dcm2niix writes its tilt-corrected copy (_Tilt_1) beside the uncorrected one.
    const QString tilted = QDir(data).filePath(QStringLiteral("ct_tilt_512x512x%1").arg(slices));
    if (!QFileInfo::exists(QDir(tilted).filePath(QStringLiteral(".complete")))) {
        out() << "writing the tilted benchmark CT series into " << tilted << Qt::endl;
        QDir(tilted).removeRecursively();
        QString error;
        if (!synthetic::writeLargeCt(tilted, 512, 512, slices, &error, 16.5)) {
            QTextStream(stderr) << error << Qt::endl;
            return 1;
        }
        QFile marker(QDir(tilted).filePath(QStringLiteral(".complete")));
        marker.open(QIODevice::WriteOnly);
    }
    QStringList tiltArgs = dcm2niixArgs;
    tiltArgs.last() = tilted;
    ours(self, tilted);
    if (!dcm2niix.isEmpty()) spawned(dcm2niix, tiltArgs);
    std::vector<double> oursTilt, oursTiltPeak, theirsTilt, theirsTiltPeak;
    double tiltMb = 0;
    for (int i = 0; i < 3; ++i) {
        const Run r = ours(self, tilted);
        oursTilt.push_back(r.ms);
        oursTiltPeak.push_back(r.peakMb);
        tiltMb = r.volumeMb;
        if (!dcm2niix.isEmpty()) {
            QDir(niiOut.path()).removeRecursively();
            QDir().mkpath(niiOut.path());
            const Run t = spawned(dcm2niix, tiltArgs);
            theirsTilt.push_back(t.ms);
            theirsTiltPeak.push_back(t.peakMb);
        }
    }
    out() << QStringLiteral(
                 "Tilted CT 512x512x%1 (16.5 degrees, a %2 MB volume after the grid grew): ours %3 ms, %4 MB peak; dcm2niix %5 ms, %6 MB peak; "
                 "ratios %7 time (target <= 1.5), %8 memory (target <= 1.3)")
                 .arg(slices)
                 .arg(tiltMb, 0, 'f', 0)
                 .arg(median(oursTilt), 0, 'f', 0)
                 .arg(median(oursTiltPeak), 0, 'f', 0)
                 .arg(median(theirsTilt), 0, 'f', 0)
                 .arg(median(theirsTiltPeak), 0, 'f', 0)
                 .arg(theirsTilt.empty() ? 0.0 : median(oursTilt) / median(theirsTilt), 0, 'f', 2)
                 .arg(theirsTiltPeak.empty() ? 0.0 : median(oursTiltPeak) / median(theirsTiltPeak), 0, 'f', 2)
          << Qt::endl;
    out() << QStringLiteral("NRRD 256^3 int16 gzip: ours %1 ms, teem-unu %2 ms, ratio %3 (target <= 1.2)")
                 .arg(median(oursNrrd), 0, 'f', 0)
                 .arg(median(theirsNrrd), 0, 'f', 0)
                 .arg(theirsNrrd.empty() ? 0.0 : median(oursNrrd) / median(theirsNrrd), 0, 'f', 2)
          << Qt::endl;
    return 0;
}
