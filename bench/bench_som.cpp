// The SOM designer's computation, measured against R's kohonen package in the same run:
//   (1) stage-1 training of a 32 x 32 grid on three attributes (scalar, gradient, second
//       derivative; weights 1, 1, 0.7) of an Engine-sized volume, 3 M steps, against kohonen's
//       online som() on the same cases, grid and number of presentations, with both QEs;
//   (2) stage-1 training of the sphere (10 subdivisions), 3 M steps;
//   (3) the RBF fit and the reduction of an Engine-sized (5.3 M voxels) and a Carp-sized
//       (32.8 M voxels) volume with 1024 centres, with the largest deviation from a direct
//       double-precision evaluation over 200,000 random voxels.
//   (4) as a user runs it: `tfdesigner-cli som train ch2.nii.gz --attributes scalar,gradient,d2
//       --map grid:32x32 --steps1 3000000 --steps2 0`, the whole process (load, signatures,
//       training, write) timed from outside, against kohonen's online som() on the same million
//       cases (computed here as the CLI computes them) for the same 3 M presentations.
// Usage: tfd_bench_som [--steps N] [--no-r] [--no-carp] [--no-ch2] [--only-ch2]
#include "BenchVolumes.h"

#include "SomReduction.h"
#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTextStream>

#include <cmath>
#include <cstdio>
#include <random>

using namespace tfd;
using namespace tfd::som;

namespace {

double seconds(QElapsedTimer& t) { return double(t.nsecsElapsed()) * 1e-9; }

struct RResult {
    bool ok = false;
    double seconds = 0.0, qe = 0.0;
    QString message;
};

// Runs kohonen's online som() on the cases (columns pre-scaled by sqrt(weight), which makes its
// plain Euclidean distance our weighted one).
RResult runKohonen(const std::vector<float>& cases, int n, const std::vector<float>& weights, long long steps, int side) {
    RResult r;
    const QString rscript = QStandardPaths::findExecutable(QStringLiteral("Rscript"));
    if (rscript.isEmpty()) {
        r.message = QStringLiteral("Rscript not found (apt-get install r-cran-kohonen)");
        return r;
    }
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("cases.csv"));
    QFile f(csv);
    if (!f.open(QIODevice::WriteOnly)) return r;
    QTextStream out(&f);
    const std::size_t count = cases.size() / std::size_t(n);
    for (std::size_t i = 0; i < count; ++i) {
        for (int a = 0; a < n; ++a) {
            if (a) out << ',';
            out << QString::number(double(cases[i * std::size_t(n) + std::size_t(a)]) * std::sqrt(double(weights[std::size_t(a)])), 'g', 7);
        }
        out << '\n';
    }
    out.flush();
    f.close();
    const long long rlen = std::max(1LL, steps / static_cast<long long>(count));
    const QString script = QStringLiteral(
                               "suppressMessages(library(kohonen)); set.seed(1);"
                               "X <- as.matrix(read.csv('%1', header=FALSE));"
                               "t <- system.time(s <- som(X, grid=somgrid(%2, %2, 'rectangular'), rlen=%3, mode='online'))[['elapsed']];"
                               "codes <- getCodes(s); qe <- mean(sqrt(rowSums((X - codes[s$unit.classif, , drop=FALSE])^2)));"
                               "cat(sprintf('%.4f %.6f\\n', t, qe))")
                               .arg(csv)
                               .arg(side)
                               .arg(rlen);
    QProcess p;
    p.start(rscript, {QStringLiteral("-e"), script});
    if (!p.waitForFinished(600000) || p.exitCode() != 0) {
        r.message = QString::fromLocal8Bit(p.readAllStandardError()).trimmed();
        return r;
    }
    const QStringList parts = QString::fromLocal8Bit(p.readAllStandardOutput()).trimmed().split(QLatin1Char(' '));
    if (parts.size() == 2) {
        r.ok = true;
        r.seconds = parts[0].toDouble();
        r.qe = parts[1].toDouble();
    }
    return r;
}

// Largest deviation of the reduced coordinates from direct double evaluation (before the 16-bit
// encoding, which adds at most 7.6e-6).
double reductionError(const RbfMap& rbf, const Signatures& sig, const MapCoordinates& coords, int samples) {
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<std::size_t> pick(0, sig.voxelCount() - 1);
    double worst = 0.0;
    std::vector<double> x(std::size_t(sig.dimension()));
    for (int s = 0; s < samples; ++s) {
        const std::size_t i = pick(rng);
        if (sig.isBackground(i)) continue;
        for (int a = 0; a < sig.dimension(); ++a) x[std::size_t(a)] = double(sig.voxel(i)[a]) / 65535.0;
        double ref[3];
        rbf.evaluate(x.data(), ref);
        for (int m = 0; m < 2; ++m) worst = std::max(worst, std::abs(std::clamp(ref[m], 0.0, 1.0) - double(coords.channel(i, m))));
    }
    return worst;
}

}  // namespace

// Section (4): the CLI on mricron's ch2 MRI, whole process and training, against kohonen.
void benchCh2AsAUserRunsIt(bool withR) {
    const QString ch2 = QStringLiteral(TFD_CH2);
    const QString cli = QCoreApplication::applicationDirPath() + QStringLiteral("/tfdesigner-cli");
    if (!QFile::exists(ch2) || !QFile::exists(cli)) {
        std::printf("ch2 as a user runs it: not run (needs %s and %s)\n", qPrintable(ch2), qPrintable(cli));
        return;
    }
    QTemporaryDir dir;
    QProcess p;
    QElapsedTimer t;
    t.start();
    p.start(cli, {QStringLiteral("som"), QStringLiteral("train"), ch2, QStringLiteral("--attributes"), QStringLiteral("scalar,gradient,d2"),
                  QStringLiteral("--map"), QStringLiteral("grid:32x32"), QStringLiteral("--steps1"), QStringLiteral("3000000"),
                  QStringLiteral("--steps2"), QStringLiteral("0"), QStringLiteral("-o"), dir.filePath(QStringLiteral("ch2.som"))});
    if (!p.waitForFinished(300000) || p.exitCode() != 0) {
        std::printf("ch2 as a user runs it: the CLI failed: %s\n", qPrintable(QString::fromLocal8Bit(p.readAllStandardError())));
        return;
    }
    const double whole = seconds(t);
    const QString out = QString::fromLocal8Bit(p.readAllStandardOutput());
    static const QRegularExpression stage1(QStringLiteral("stage 1: \\d+ steps, ([0-9.]+) s, QE ([0-9.]+)"));
    const auto m = stage1.match(out);
    const double training = m.hasMatch() ? m.captured(1).toDouble() : 0.0;
    std::printf("ch2 (181x217x181), som train grid 32x32, 3 M steps: whole process %.3f s, training %.3f s, QE %s\n", whole, training,
                qPrintable(m.captured(2)));
    if (!withR) return;
    NullJobControl control;
    QString error;
    const auto volume = VolumeIO::open(ch2, control, &error);
    if (!volume) return;
    SignatureParameters params;
    params.attributes.clear();  // the CLI's --attributes replaces the default list
    for (const char* name : {"scalar", "gradient", "d2"}) params.attributes.push_back(*parseSomAttribute(QLatin1String(name)));
    const Signatures sig = Signatures::compute(*volume, params);
    const std::vector<float> cases = sig.sampleCases(1'000'000, 1);
    const RResult r = runKohonen(cases, sig.dimension(), sig.weights(), 3'000'000, 32);
    if (!r.ok) {
        std::printf("kohonen on ch2: not run (%s)\n", qPrintable(r.message));
        return;
    }
    std::printf("kohonen som(), online, ch2's %zu cases, 3 M presentations: %.3f s, QE %.5f -> ours %.1fx (whole process), %.1fx (training)\n",
                cases.size() / std::size_t(sig.dimension()), r.seconds, r.qe, r.seconds / whole, training > 0 ? r.seconds / training : 0.0);
}

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    long long steps = 3'000'000;
    if (const int i = int(args.indexOf(QStringLiteral("--steps"))); i > 0 && i + 1 < args.size()) steps = args[i + 1].toLongLong();
    const bool withR = !args.contains(QStringLiteral("--no-r"));
    const bool withCarp = !args.contains(QStringLiteral("--no-carp"));
    if (!args.contains(QStringLiteral("--no-ch2"))) benchCh2AsAUserRunsIt(withR);
    if (args.contains(QStringLiteral("--only-ch2"))) return 0;

    auto phantom = SamplePhantom::create(160);
    auto engine = bench::resampled(*phantom, {256, 256, 128}, ScalarType::UInt8);
    SignatureParameters params;
    params.attributes = {{SomAttribute::Scalar, 0, 1.0}, {SomAttribute::Gradient, 0, 1.0}, {SomAttribute::SecondDerivative, 0, 0.7}};
    QElapsedTimer t;
    t.start();
    const Signatures sig = Signatures::compute(*engine, params);
    std::printf("signatures, 256x256x128 (5.3 M voxels), 3 attributes: %.3f s\n", seconds(t));
    const std::vector<float> cases = sig.sampleCases(100000, 1);
    const std::size_t caseCount = cases.size() / 3;
    const std::vector<float> weights = sig.weights();

    SomTrainingParameters tp;
    tp.steps1 = steps;
    tp.steps2 = 0;
    SomMap grid(SomTopology::grid(32, 32), weights, 1);
    t.restart();
    grid.trainStage(1, cases.data(), caseCount, tp);
    const double ourGrid = seconds(t);
    const SomQuality q = grid.quality(cases.data(), caseCount, caseCount);
    std::printf("stage 1, grid 32x32, %lld steps: %.3f s, QE %.5f, TE %.4f\n", steps, ourGrid, q.quantizationError, q.topographicError);

    SomMap sphere(SomTopology::sphere(10), weights, 1);
    t.restart();
    sphere.trainStage(1, cases.data(), caseCount, tp);
    const double ourSphere = seconds(t);
    const SomQuality qs = sphere.quality(cases.data(), caseCount, caseCount);
    std::printf("stage 1, sphere 10 (%d nodes), %lld steps: %.3f s, QE %.5f, TE %.4f\n", sphere.topology().cellCount(), steps, ourSphere,
                qs.quantizationError, qs.topographicError);

    if (withR) {
        const RResult r = runKohonen(cases, 3, weights, steps, 32);
        if (r.ok)
            std::printf("kohonen som(), online, grid 32x32, %lld presentations: %.3f s, QE %.5f  -> ours %.1fx faster, QE ratio %.3f\n", steps,
                        r.seconds, r.qe, r.seconds / ourGrid, q.quantizationError / r.qe);
        else
            std::printf("kohonen: not run (%s)\n", qPrintable(r.message));
    }

    t.restart();
    const RbfMap rbf(grid);
    std::printf(
        "RBF fit, 1024 cells (%d centres after merging coinciding cells; shape by leave-one-out): %.3f s, c = %.4f, "
        "LOO error %.2e, rcond %.1e, ridge %.1e\n",
        rbf.centreCount(), seconds(t), rbf.shape(), rbf.leaveOneOutError(), rbf.reciprocalCondition(), rbf.ridge());
    t.restart();
    auto coords = rbf.reduce(sig, QStringLiteral("bench"));
    const double engineSeconds = seconds(t);
    std::printf("reduction, Engine-sized 256x256x128 (5.3 M voxels): %.3f s, max deviation from double %.2e\n", engineSeconds,
                reductionError(rbf, sig, *coords, 200000));
    for (int bits : {8, 10, 12}) {
        t.restart();
        auto cq = rbf.reduce(sig, QStringLiteral("bench-q"), nullptr, bits);
        const double s = seconds(t);
        std::printf("  first-order variant at %d bits per attribute: %.3f s, max deviation %.2e\n", bits, s, reductionError(rbf, sig, *cq, 200000));
    }
    std::printf("  output: 3 x 16 bits per voxel = %.1f MB beyond the source\n", double(coords->voxelCount()) * 6.0 / 1e6);

    if (withCarp) {
        auto carp = bench::resampled(*phantom, {256, 256, 512}, ScalarType::Int16);
        t.restart();
        const Signatures sigCarp = Signatures::compute(*carp, params);
        std::printf("signatures, 256x256x512 (32.8 M voxels): %.3f s\n", seconds(t));
        const std::vector<float> carpCases = sigCarp.sampleCases(100000, 1);
        SomMap carpMap(SomTopology::grid(32, 32), weights, 1);
        SomTrainingParameters quick = tp;
        quick.steps1 = 300000;
        carpMap.trainStage(1, carpCases.data(), carpCases.size() / 3, quick);
        const RbfMap carpRbf(carpMap);
        t.restart();
        auto carpCoords = carpRbf.reduce(sigCarp, QStringLiteral("bench-carp"));
        const double carpSeconds = seconds(t);
        std::printf("reduction, Carp-sized 256x256x512 (32.8 M voxels), %d centres: %.3f s, max deviation from double %.2e\n", carpRbf.centreCount(),
                    carpSeconds, reductionError(carpRbf, sigCarp, *carpCoords, 200000));
    }
    std::printf("thesis (Athlon 64 3700+): 3 M steps 57 s (grid), sphere 151 s; reduction Engine 140 s, Carp 845 s\n");
    return 0;
}
