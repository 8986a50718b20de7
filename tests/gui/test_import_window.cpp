// Import as a user meets it in the window: a PACS-like folder dropped on the window opens the
// DICOM browser when it holds several series (the user double-clicks one), a single series opens
// at once with its notes shown, a raw file asks for its layout in the raw dialog (driven with
// keys), and several files become one multi-field volume. Screenshots go to the test output.

#include "DicomBrowserDialog.h"
#include "MainWindow.h"
#include "RawImportDialog.h"
#include "VolumeView.h"

#include "../data/SyntheticDicom.h"

#include "tfd/SamplePhantom.h"
#include "tfd/VolumeIO.h"

#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QUrl>

#include <functional>

using namespace tfd;
using tfd::app::MainWindow;

namespace {

// Runs `fn` on the modal dialog of type D once it is up (modal dialogs block the test's flow).
template <class D>
void whenModal(std::function<void(D*)> fn) {
    auto* timer = new QTimer;
    timer->setInterval(50);
    QObject::connect(timer, &QTimer::timeout, [timer, fn] {
        if (auto* d = qobject_cast<D*>(QApplication::activeModalWidget())) {
            timer->stop();
            timer->deleteLater();
            fn(d);
        }
    });
    timer->start();
}

void drop(QWidget& target, const QStringList& paths) {
    auto* mime = new QMimeData;
    QList<QUrl> urls;
    for (const QString& p : paths) urls << QUrl::fromLocalFile(p);
    mime->setUrls(urls);
    const QPoint at = target.rect().center();
    QDragEnterEvent enter(at, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&target, &enter);
    QDropEvent dropEvent(at, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&target, &dropEvent);
    delete mime;
}

void replaceText(QSpinBox* box, const QString& text) {
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
}

}  // namespace

class TestImportWindow : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void initTestCase() {
        tfd::app::VolumeView::requestSurfaceFormat();
        QString error;
        QVERIFY2(!synthetic::writeAll(m_dir.filePath(QStringLiteral("dicom")), &error).isEmpty(), qPrintable(error));
    }

    void droppedFolderWithTwoSeriesOpensTheBrowser() {
        MainWindow w;
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSignalSpy opened(&w, &MainWindow::volumeOpened);
        bool browserSeen = false;
        whenModal<app::DicomBrowserDialog>([&](app::DicomBrowserDialog* browser) {
            browserSeen = true;
            auto* tree = browser->findChild<QTreeWidget*>(QStringLiteral("dicomSeriesTree"));
            QTreeWidgetItem* second = nullptr;
            int seriesRows = 0;
            for (QTreeWidgetItemIterator it(tree); *it; ++it) {
                if ((*it)->text(3).isEmpty()) continue;  // patient and study rows
                ++seriesRows;
                if ((*it)->text(0).contains(QStringLiteral("Second series"))) second = *it;
            }
            QCOMPARE(seriesRows, 2);
            QVERIFY(second);
            QCOMPARE(second->text(4), QStringLiteral("20 x 20 x 8"));
            QCOMPARE(second->text(1), QStringLiteral("CT"));
            browser->grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/dicom-browser.png"));
            tree->scrollToItem(second);
            const QRect rect = tree->visualItemRect(second);
            QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
            QTest::mouseDClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
        });
        drop(w, {m_dir.filePath(QStringLiteral("dicom/two_series"))});
        QVERIFY(opened.wait(30000));
        QVERIFY(browserSeen);
        QCOMPARE(w.document().volume()->dimensions(), (Volume::Dimensions{20, 20, 8}));
        QCOMPARE(opened.first().first().toString(), VolumeIO::dicomSeriesSource(m_dir.filePath(QStringLiteral("dicom/two_series")), 1));
    }

    void singleSeriesOpensAtOnceWithItsNotes() {
        MainWindow w;
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSignalSpy opened(&w, &MainWindow::volumeOpened);
        w.openPaths({m_dir.filePath(QStringLiteral("dicom/missing_slice"))});
        QVERIFY(opened.wait(30000));
        QCOMPARE(w.document().volume()->dimensions(), (Volume::Dimensions{32, 24, 20}));
        auto* notes = w.findChild<QMessageBox*>(QStringLiteral("importWarnings"));
        QVERIFY(notes);
        QVERIFY(notes->isVisible());
        QVERIFY2(notes->informativeText().contains(QStringLiteral("missing slices")), qPrintable(notes->informativeText()));
        QTest::qWait(300);
        w.grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/import-notes.png"));
        notes->close();
    }

    void browserListsTheSkippedFiles() {
        NullJobControl control;
        const auto scan = dicom::Importer::scan(m_dir.filePath(QStringLiteral("dicom/shuffled")), control);
        app::DicomBrowserDialog browser(m_dir.filePath(QStringLiteral("dicom/shuffled")), scan);
        browser.show();
        QVERIFY(QTest::qWaitForWindowExposed(&browser));
        auto* toggle = browser.findChild<QToolButton*>(QStringLiteral("dicomSkippedToggle"));
        auto* list = browser.findChild<QTreeWidget*>(QStringLiteral("dicomSkippedList"));
        QCOMPARE(toggle->text(), QStringLiteral("2 file(s) skipped"));
        QVERIFY(!list->isVisible());
        QTest::mouseClick(toggle, Qt::LeftButton);
        QVERIFY(list->isVisible());
        QCOMPARE(list->topLevelItemCount(), 2);
        QCOMPARE(browser.selectedIndex(), 0);  // the only series, chosen from the start
    }

    void rawFileAsksForItsLayout() {
        // 8 x 8 x 4 uint16 voxels, big endian, in a file whose name says nothing.
        const QString path = m_dir.filePath(QStringLiteral("scan.raw"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        for (int i = 0; i < 8 * 8 * 4; ++i) {
            const char bytes[2] = {char(i >> 8), char(i & 0xff)};
            file.write(bytes, 2);
        }
        file.close();
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSignalSpy opened(&w, &MainWindow::volumeOpened);
        bool dialogSeen = false;
        whenModal<app::RawImportDialog>([&](app::RawImportDialog* dialog) {
            dialogSeen = true;
            auto* check = dialog->findChild<QLabel*>(QStringLiteral("rawSizeCheck"));
            auto* open = dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Open);
            replaceText(dialog->findChild<QSpinBox*>(QStringLiteral("rawDimx")), QStringLiteral("8"));
            replaceText(dialog->findChild<QSpinBox*>(QStringLiteral("rawDimy")), QStringLiteral("8"));
            replaceText(dialog->findChild<QSpinBox*>(QStringLiteral("rawDimz")), QStringLiteral("40"));
            QVERIFY2(check->text().contains(QStringLiteral("only 512")), qPrintable(check->text()));
            QVERIFY(!open->isEnabled());
            replaceText(dialog->findChild<QSpinBox*>(QStringLiteral("rawDimz")), QStringLiteral("4"));
            auto* type = dialog->findChild<QComboBox*>(QStringLiteral("rawType"));
            type->setCurrentIndex(type->findText(QStringLiteral("uint16")));
            auto* endian = dialog->findChild<QComboBox*>(QStringLiteral("rawEndian"));
            endian->setCurrentIndex(1);
            QVERIFY2(check->text().contains(QStringLiteral("exactly these 512 bytes")), qPrintable(check->text()));
            QVERIFY(open->isEnabled());
            dialog->grab().save(QStringLiteral(TFD_TEST_OUTPUT_DIR "/raw-dialog.png"));
            QTest::mouseClick(open, Qt::LeftButton);
        });
        w.openPaths({path});
        QVERIFY(dialogSeen);
        QVERIFY(opened.wait(30000));
        const auto& v = *w.document().volume();
        QCOMPARE(v.dimensions(), (Volume::Dimensions{8, 8, 4}));
        QCOMPARE(v.primary().type(), ScalarType::UInt16);
        QCOMPARE(v.primary().value(v.index(3, 2, 1)), double(1 * 64 + 2 * 8 + 3));  // big endian read right
    }

    void severalFilesBecomeOneMultiFieldVolume() {
        const QString a = m_dir.filePath(QStringLiteral("density.nrrd")), b = m_dir.filePath(QStringLiteral("temperature.nii.gz"));
        QString error;
        QVERIFY2(VolumeIO::write(*SamplePhantom::create(24), a, &error), qPrintable(error));
        QVERIFY2(VolumeIO::write(*SamplePhantom::create(24), b, &error), qPrintable(error));
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSignalSpy opened(&w, &MainWindow::volumeOpened);
        drop(w, {a, b});
        QVERIFY(opened.wait(30000));
        QCOMPARE(w.document().volume()->fieldCount(), 2);
        QCOMPARE(w.document().volume()->field(1).name(), QStringLiteral("temperature"));
    }
};

QTEST_MAIN(TestImportWindow)
#include "test_import_window.moc"
