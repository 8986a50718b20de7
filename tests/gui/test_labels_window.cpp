// Label maps in the main window as a user works with them: a .seg.nrrd of the sample's materials
// (known by construction) opened in the Labels panel lists its segments with names, colours and
// voxel counts and draws in the GL view; a label hidden with the keyboard on the list, an opacity
// typed, a TF from a file for the values inside one, Hide all clicked, each one undo step; the labels drawn on the slices; the session keeps
// the label map and the TF and round-trips byte for byte. Screenshots go to the test output.
#include "MprPanel.h"
#include "VolumeView.h"
#include "WindowTestSupport.h"

#include "TestData.h"
#include "tfd/LabelMapIO.h"
#include "tfd/SamplePhantom.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>

using namespace tfd;
using tfd::app::MainWindow;

namespace {

constexpr int kSize = 96;

// The sample's shell, spine and vessel as painted, on its grid, as a .seg.nrrd.
bool writePhantomLabels(const QString& path) {
    const auto volume = SamplePhantom::create(kSize);
    std::vector<std::uint16_t> values(volume->voxelCount(), 0);
    for (int z = 0; z < kSize; ++z)
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                auto n = [](int i) { return (2.0 * i + 1.0) / kSize - 1.0; };
                const double m = SamplePhantom::materialAt(n(x), n(y), n(z));
                values[volume->index(x, y, z)] = m == SamplePhantom::kShell    ? 1
                                                 : m == SamplePhantom::kSpine  ? 2
                                                 : m == SamplePhantom::kVessel ? 3
                                                                               : 0;
            }
    const auto field = labels::makeLabelField(volume->dimensions(), values,
                                              {{1, QStringLiteral("shell"), QColor(230, 210, 170)},
                                               {2, QStringLiteral("spine"), QColor(60, 110, 240)},
                                               {3, QStringLiteral("vessel"), QColor(220, 40, 40)}},
                                              QStringLiteral("phantom"));
    QString error;
    const bool ok = labels::LabelMapIO::write(*field, *volume, path, &error);
    if (!ok) qWarning("%s", qPrintable(error));
    return ok;
}

int pixelsLike(const QImage& image, const std::function<bool(const QColor&)>& like) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) n += like(image.pixelColor(x, y));
    return n;
}

}  // namespace

class TestLabelsWindow : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void openEditUndoAndTheSession() {
        const QString seg = m_dir.filePath(QStringLiteral("phantom.seg.nrrd"));
        QVERIFY(writePhantomLabels(seg));
        const QString first = m_dir.filePath(QStringLiteral("labels.tfds")), second = m_dir.filePath(QStringLiteral("again.tfds"));
        {
            MainWindow w;
            QVERIFY(test::showAndOpen(w, QSize(1500, 950), QStringLiteral("sample:%1").arg(kSize)));
            QVERIFY2(test::raisePluginDock(w, QStringLiteral("org.tfdesigner.labels")), "the Labels plugin's dock is missing");
            auto* panel = w.findChild<QWidget*>(QStringLiteral("labelsPanel"));
            auto* list = w.findChild<QTreeWidget*>(QStringLiteral("labelsList"));
            auto* status = w.findChild<QLabel*>(QStringLiteral("labelsStatus"));
            auto* opacity = w.findChild<QDoubleSpinBox*>(QStringLiteral("labelsOpacity"));
            auto* onSlices = w.findChild<QCheckBox*>(QStringLiteral("labelsOnSlices"));
            QVERIFY(panel && list && status && opacity && onSlices);
            QUndoStack& undo = *w.document().undoStack();

            // The file dialog's choice, as the Open button hands it on.
            QVERIFY(QMetaObject::invokeMethod(panel, "openLabelMap", Q_ARG(QString, seg)));
            QTRY_VERIFY_WITH_TIMEOUT(w.document().transferFunction().kind() == QStringLiteral("label-map"), 30000);
            QTRY_COMPARE(list->topLevelItemCount(), 3);
            QTRY_VERIFY2(status->text().contains(QLatin1String("3 labels")), qPrintable(status->text()));
            QVERIFY(list->topLevelItem(1)->text(0).contains(QLatin1String("spine")));
            QVERIFY(list->topLevelItem(1)->text(1).remove(QLatin1Char(',')).toInt() > 100);
            QTRY_VERIFY_WITH_TIMEOUT(w.view()->drawError().isEmpty(), 30000);
            QTest::qWait(300);
            const QImage all = w.view()->grabFramebuffer();
            const int blue = pixelsLike(all, [](const QColor& c) { return c.blue() > 120 && c.blue() > 2 * c.red(); });
            const int red = pixelsLike(all, [](const QColor& c) { return c.red() > 120 && c.red() > 2 * c.green() && c.red() > 2 * c.blue(); });
            qInfo("the view: %d spine pixels, %d vessel pixels", blue, red);
            QVERIFY(blue > 200 && red > 50);

            // Hide the shell with the keyboard on its row: one undo step, and it is undone.
            const int steps = undo.count();
            list->setFocus();
            list->setCurrentItem(list->topLevelItem(0));
            QTest::keyClick(list, Qt::Key_Space);
            QTRY_COMPARE(list->topLevelItem(0)->checkState(0), Qt::Unchecked);
            QTRY_COMPARE(undo.count(), steps + 1);
            QVERIFY(w.document().transferFunction().toJson().value("labels").toArray()[0].toObject().value("visible").toBool() == false);
            undo.undo();
            QTRY_COMPARE(list->topLevelItem(0)->checkState(0), Qt::Checked);
            undo.redo();

            // The vessel's opacity typed in.
            list->setCurrentItem(list->topLevelItem(2));
            opacity->setFocus();
            opacity->selectAll();
            QTest::keyClicks(opacity, QStringLiteral("0.5"));
            QTest::keyClick(opacity, Qt::Key_Return);
            QTRY_VERIFY(list->topLevelItem(2)->text(2).startsWith(QLatin1String("50")));

            // The spine's values through a TF from a file (the last entry of "Values inside",
            // reached with End), one undo step; a file that holds no TF is refused by name.
            const ValueRange range = w.document().volume()->primary().range();
            const QString rampPath = m_dir.filePath(QStringLiteral("ramp.json"));
            QJsonObject ramp{{"kind", "tf1d"},
                             {"range", QJsonArray{range.min, range.max}},
                             {"tableSize", 256},
                             {"points", QJsonArray{QJsonArray{range.min, 0.0, 0.4, 1.0, 0.0}, QJsonArray{range.max, 1.0, 1.0, 0.2, 1.0}}}};
            QFile rampFile(rampPath);
            QVERIFY(rampFile.open(QIODevice::WriteOnly) && rampFile.write(QJsonDocument(ramp).toJson()) > 0);
            rampFile.close();
            auto* valueTf = w.findChild<QComboBox*>(QStringLiteral("labelsValueTf"));
            QVERIFY(valueTf);
            auto spineTf = [&] { return w.document().transferFunction().toJson().value("labels").toArray()[1].toObject().contains("tf"); };
            list->setCurrentItem(list->topLevelItem(1));
            QVERIFY(!spineTf());
            const int beforeTf = undo.count();
            test::answerNextFileDialog(rampPath);
            valueTf->setFocus();
            QTest::keyClick(valueTf, Qt::Key_End);
            QTRY_VERIFY2(spineTf(), qPrintable(status->text() + QStringLiteral(" | index ") + QString::number(valueTf->currentIndex()) +
                                               QStringLiteral(" of ") + QString::number(valueTf->count())));
            QCOMPARE(undo.count(), beforeTf + 1);
            QVERIFY2(status->text().contains(QLatin1String("ramp.json")), qPrintable(status->text()));
            undo.undo();
            QTRY_VERIFY(!spineTf());
            undo.redo();
            QTRY_VERIFY(spineTf());
            const QString badPath = m_dir.filePath(QStringLiteral("bad.json"));
            QFile bad(badPath);
            QVERIFY(bad.open(QIODevice::WriteOnly) && bad.write("not a transfer function") > 0);
            bad.close();
            test::answerNextFileDialog(badPath);
            valueTf->setCurrentIndex(0);
            QTest::keyClick(valueTf, Qt::Key_End);
            QTRY_VERIFY2(status->text().contains(QLatin1String("bad.json")), qPrintable(status->text()));
            QCOMPARE(undo.count(), beforeTf + 1);
            QVERIFY(spineTf());  // what the label had stays

            // The labels on the slices, for the screenshot.
            QTest::mouseClick(onSlices, Qt::LeftButton);
            QVERIFY(w.interaction().labelOverlay(QStringLiteral("labels")));
            QVERIFY(test::raiseDock(w.slices()));
            QTRY_VERIFY_WITH_TIMEOUT(w.view()->drawError().isEmpty(), 30000);
            QTest::qWait(300);
            w.grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/labels-window.png"));

            // Hide all: nothing drawn; undone.
            QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("labelsHideAll")), Qt::LeftButton);
            QTRY_COMPARE(list->topLevelItem(1)->checkState(0), Qt::Unchecked);
            undo.undo();
            QTRY_COMPARE(list->topLevelItem(1)->checkState(0), Qt::Checked);
            QVERIFY(w.saveSession(first));
        }
        MainWindow w;
        QVERIFY(test::showAndOpenSession(w, QSize(1500, 950), first));
        QCOMPARE(w.document().transferFunction().kind(), QStringLiteral("label-map"));
        auto* list = w.findChild<QTreeWidget*>(QStringLiteral("labelsList"));
        QTRY_COMPARE(list->topLevelItemCount(), 3);
        QCOMPARE(list->topLevelItem(0)->checkState(0), Qt::Unchecked);  // the shell, hidden before saving
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->drawError().isEmpty(), 60000);
        QVERIFY(w.saveSession(second));
        QVERIFY2(test::sameBytes(first, second), "the session with a label map changed on its way through the window");
    }
};

QTEST_MAIN(TestLabelsWindow)
#include "test_labels_window.moc"
