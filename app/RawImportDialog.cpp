#include "RawImportDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

namespace tfd::app {

namespace {
const ScalarType kTypes[] = {ScalarType::UInt8,  ScalarType::Int8,  ScalarType::UInt16, ScalarType::Int16,
                             ScalarType::UInt32, ScalarType::Int32, ScalarType::Float32};
}

RawImportDialog::RawImportDialog(const QString& path, QWidget* parent) : QDialog(parent), m_path(path), m_fileSize(QFileInfo(path).size()) {
    setObjectName(QStringLiteral("rawImportDialog"));
    setWindowTitle(tr("Open Raw Volume: %1").arg(QFileInfo(path).fileName()));
    bool complete = false;
    const RawParameters guess = RawParameters::guessFromName(path, m_fileSize, &complete);
    auto* form = new QFormLayout(this);
    form->addRow(new QLabel(tr("%1 holds %2 bytes and no header describing them.").arg(QFileInfo(path).fileName()).arg(m_fileSize), this));

    auto* dims = new QHBoxLayout;
    auto* spacing = new QHBoxLayout;
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        m_dims[i] = new QSpinBox(this);
        m_dims[i]->setObjectName(QStringLiteral("rawDim%1").arg(QLatin1String(axes[i])));
        m_dims[i]->setRange(1, 65535);
        m_dims[i]->setValue(std::max(1, guess.dimensions[std::size_t(i)]));
        dims->addWidget(m_dims[i]);
        m_spacing[i] = new QDoubleSpinBox(this);
        m_spacing[i]->setObjectName(QStringLiteral("rawSpacing%1").arg(QLatin1String(axes[i])));
        m_spacing[i]->setRange(1e-4, 1e4);
        m_spacing[i]->setDecimals(4);
        m_spacing[i]->setValue(guess.spacing[std::size_t(i)]);
        spacing->addWidget(m_spacing[i]);
        connect(m_dims[i], &QSpinBox::valueChanged, this, &RawImportDialog::updateCheck);
    }
    form->addRow(tr("Dimensions (x, y, z):"), dims);
    m_type = new QComboBox(this);
    m_type->setObjectName(QStringLiteral("rawType"));
    for (ScalarType t : kTypes) m_type->addItem(scalarTypeName(t), int(t));
    m_type->setCurrentIndex(m_type->findData(int(guess.type)));
    form->addRow(tr("Voxel type:"), m_type);
    m_endian = new QComboBox(this);
    m_endian->setObjectName(QStringLiteral("rawEndian"));
    m_endian->addItems({tr("Little endian (PC)"), tr("Big endian")});
    m_endian->setCurrentIndex(guess.bigEndian ? 1 : 0);
    form->addRow(tr("Byte order:"), m_endian);
    m_header = new QSpinBox(this);
    m_header->setObjectName(QStringLiteral("rawHeader"));
    m_header->setRange(0, std::numeric_limits<int>::max());
    m_header->setValue(int(std::max<qint64>(guess.headerBytes, 0)));
    m_fromEnd = new QCheckBox(tr("The voxels end the file (skip whatever comes first)"), this);
    m_fromEnd->setObjectName(QStringLiteral("rawFromEnd"));
    m_fromEnd->setChecked(guess.headerBytes == -1);
    form->addRow(tr("Header bytes:"), m_header);
    form->addRow(QString(), m_fromEnd);
    form->addRow(tr("Spacing (x, y, z):"), spacing);
    m_check = new QLabel(this);
    m_check->setObjectName(QStringLiteral("rawSizeCheck"));
    m_check->setWordWrap(true);
    form->addRow(m_check);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
    m_open = buttons->button(QDialogButtonBox::Open);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
    connect(m_type, &QComboBox::currentIndexChanged, this, &RawImportDialog::updateCheck);
    connect(m_header, &QSpinBox::valueChanged, this, &RawImportDialog::updateCheck);
    connect(m_fromEnd, &QCheckBox::toggled, this, [this](bool on) {
        m_header->setEnabled(!on);
        updateCheck();
    });
    m_header->setEnabled(!m_fromEnd->isChecked());
    updateCheck();
}

RawParameters RawImportDialog::parameters() const {
    RawParameters p;
    for (int i = 0; i < 3; ++i) {
        p.dimensions[std::size_t(i)] = m_dims[i]->value();
        p.spacing[std::size_t(i)] = m_spacing[i]->value();
    }
    p.type = ScalarType(m_type->currentData().toInt());
    p.bigEndian = m_endian->currentIndex() == 1;
    p.headerBytes = m_fromEnd->isChecked() ? -1 : m_header->value();
    return p;
}

void RawImportDialog::updateCheck() {
    const RawParameters p = parameters();
    const qint64 voxelBytes = qint64(p.dimensions[0]) * p.dimensions[1] * p.dimensions[2] * qint64(scalarSize(p.type));
    const qint64 needed = voxelBytes + std::max<qint64>(p.headerBytes, 0);
    const bool fits = p.headerBytes == -1 ? voxelBytes <= m_fileSize : needed <= m_fileSize;
    const bool exact = p.headerBytes == -1 ? voxelBytes <= m_fileSize : needed == m_fileSize;
    m_check->setText(fits ? (exact ? tr("The file holds exactly these %1 bytes.").arg(needed)
                                   : tr("These voxels take %1 of the file's %2 bytes; the rest is left unread.").arg(voxelBytes).arg(m_fileSize))
                          : tr("These voxels need %1 bytes, but the file holds only %2.").arg(needed).arg(m_fileSize));
    m_check->setStyleSheet(fits ? QString() : QStringLiteral("color: #c03030;"));
    m_open->setEnabled(fits);
}

}  // namespace tfd::app
