// The visibility commands as scripts use them, on the built-in sample and the real scans: the
// histogram's JSON (bins in data units, their sum equal to the summed pixel opacity), and `visible`
// writing a TF that `render` reads, with the shares before and after.
#include "CliRun.h"
#include "FileSupport.h"
#include "TestData.h"

#include "tfd/TransferFunction1D.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using tfd::test::cli;

class TestVisibilityCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

    QString path(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void theHistogramAsJson() {
        // The sample's values are CT-like (HU): soft tissue near 40, bone above 300.
        tfd::TransferFunction1D tf(tfd::ValueRange{-1000, 2000});
        tf.setPoints({{-100, {0.9f, 0.6f, 0.5f, 0.f}},
                      {40, {0.9f, 0.6f, 0.5f, 0.2f}},
                      {150, {0.9f, 0.6f, 0.5f, 0.f}},
                      {250, {1.f, 1.f, 0.9f, 0.f}},
                      {600, {1.f, 1.f, 0.9f, 0.8f}},
                      {2000, {1.f, 1.f, 0.9f, 0.8f}}});
        QVERIFY(tfd::test::writeFile(path("default.json"), QJsonDocument(tf.toJson()).toJson()));
        const auto run = cli({QStringLiteral("visibility"), QStringLiteral("sample:"), QStringLiteral("--tf"), path("default.json"),
                              QStringLiteral("--size"), QStringLiteral("96x80"), QStringLiteral("--azimuth"), QStringLiteral("40"),
                              QStringLiteral("--json")});
        QVERIFY2(run.code == 0, run.err.constData());
        const QJsonObject json = QJsonDocument::fromJson(run.out).object();
        QCOMPARE(json.value("pixels").toArray(), (QJsonArray{96, 80}));
        const QJsonArray bins = json.value("visibility").toArray();
        QCOMPARE(bins.size(), json.value("x").toObject().value("bins").toInt());
        double sum = 0.0;
        for (const auto& b : bins) sum += b.toDouble();
        QVERIFY(sum > 100.0);
        QVERIFY(std::abs(sum - json.value("accumulatedAlpha").toDouble()) < 1e-6 * sum);
        QVERIFY(json.value("x").toObject().value("max").toDouble() > json.value("x").toObject().value("min").toDouble());
        QVERIFY(!json.value("ranges").toArray().isEmpty());
        // Wrong usage and bad input name the problem.
        QCOMPARE(cli({QStringLiteral("visibility"), QStringLiteral("sample:")}).code, 2);
        const auto missing = cli({QStringLiteral("visibility"), QStringLiteral("sample:"), QStringLiteral("--tf"), path("nope.json")});
        QCOMPARE(missing.code, 1);
        QVERIFY(missing.err.contains("nope.json"));
        const auto badSize = cli({QStringLiteral("visibility"), QStringLiteral("sample:"), QStringLiteral("--tf"), path("default.json"),
                                  QStringLiteral("--size"), QStringLiteral("0x9")});
        QCOMPARE(badSize.code, 2);
        QVERIFY(badSize.err.contains("--size"));
    }

    // ch2 (a real MRI): make the brain's range visible through the scalp, as a user would, then
    // render the result.
    void visibleWritesATfThatRenders() {
        TFD_REQUIRE_FILE(tfd::test::ch2Path(), "Debian's mricron-data");
        const QString ch2 = tfd::test::ch2Path();
        // The scalp's fat (bright, outside) nearly opaque, the white matter's values faint (the
        // picture in the README).
        tfd::TransferFunction1D tf(tfd::ValueRange{0, 255});
        tf.setPoints({{70, {0.8f, 0.8f, 0.9f, 0.f}},
                      {90, {0.9f, 0.85f, 0.8f, 0.04f}},
                      {125, {0.9f, 0.85f, 0.8f, 0.04f}},
                      {130, {0.8f, 0.8f, 0.9f, 0.f}},
                      {135, {1.f, 0.9f, 0.7f, 0.f}},
                      {160, {1.f, 0.9f, 0.7f, 0.9f}},
                      {255, {1.f, 0.9f, 0.7f, 0.9f}}});
        QVERIFY(tfd::test::writeFile(path("ch2.json"), QJsonDocument(tf.toJson()).toJson()));
        const auto run = cli({QStringLiteral("visible"), ch2, QStringLiteral("--tf"), path("ch2.json"), QStringLiteral("--range"),
                              QStringLiteral("88,127"), QStringLiteral("-o"), path("ch2-visible.json"), QStringLiteral("--json")});
        QVERIFY2(run.code == 0, run.err.constData());
        const QJsonObject summary = QJsonDocument::fromJson(run.out).object();
        qInfo("ch2, white matter range: share %.3f -> %.3f (%d evaluations, %d ms)", summary.value("before").toDouble(),
              summary.value("after").toDouble(), summary.value("evaluations").toInt(), summary.value("milliseconds").toInt());
        QVERIFY(summary.value("after").toDouble() > summary.value("before").toDouble() + 0.2);
        QVERIFY(summary.value("after").toDouble() > 0.5);
        // The file is a TF (with the summary beside it) that render reads.
        const auto rendered = cli(
            {QStringLiteral("render"), ch2, QStringLiteral("--tf"), path("ch2-visible.json"), QStringLiteral("-o"), path("ch2.png")});
        QVERIFY2(rendered.code == 0, rendered.err.constData());
        QVERIFY(QFile::exists(path("ch2.png")));
        // Balance on the same TF.
        const auto balanced = cli({QStringLiteral("visible"), ch2, QStringLiteral("--tf"), path("ch2.json"), QStringLiteral("--balance"),
                                   QStringLiteral("-o"), path("ch2-balanced.json"), QStringLiteral("--json")});
        QVERIFY2(balanced.code == 0, balanced.err.constData());
        const QJsonObject b = QJsonDocument::fromJson(balanced.out).object();
        QVERIFY(b.value("spreadAfter").toDouble() < b.value("spreadBefore").toDouble());
        // --range and --balance together, or neither, is wrong usage.
        QCOMPARE(cli({QStringLiteral("visible"), ch2, QStringLiteral("--tf"), path("ch2.json"), QStringLiteral("-o"), path("x.json")}).code, 2);
    }
};

QTEST_GUILESS_MAIN(TestVisibilityCli)
#include "test_visibility_cli.moc"
