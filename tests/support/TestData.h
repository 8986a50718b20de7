#pragma once
// Where the real scans are, for every test, and one way to require them. The clone carries the
// Philips head CT and the DICOM validation sets (tests/data/real); ch2 and pydicom's files come
// from Debian packages (scripts/deps --test). A missing file is a failure that names the file and
// what provides it: a test that skipped would pass on a clone that tests nothing.
#include <QFileInfo>
#include <QString>
#include <QTest>

namespace tfd::test {

// A path under tests/data/real, e.g. realData("ct-philips-head-5mm").
inline QString realData(const QString& relative) { return QStringLiteral(TFD_REAL_DATA "/") + relative; }
inline QString philipsCtFolder() { return realData(QStringLiteral("ct-philips-head-5mm")); }
inline QString ch2Path() { return QStringLiteral(TFD_CH2); }
// A file of pydicom's test set, e.g. pydicomFile("JPEG2000.dcm").
inline QString pydicomFile(const QString& name) { return QStringLiteral(TFD_PYDICOM_TEST_FILES "/") + name; }

inline QString missingMessage(const QString& path, const char* providedBy) {
    return QStringLiteral("%1 is missing (%2)").arg(path, QLatin1String(providedBy));
}

}  // namespace tfd::test

// Fails the current test function when `path` does not exist; `providedBy` says where it comes from.
#define TFD_REQUIRE_FILE(path, providedBy) QVERIFY2(QFileInfo::exists(path), qPrintable(::tfd::test::missingMessage((path), (providedBy))))

// Fails the current test function when a program the suite runs is not installed.
#define TFD_REQUIRE_PROGRAM(found, what) QVERIFY2(!(found).isEmpty(), what " is not installed: scripts/deps --test installs it")
