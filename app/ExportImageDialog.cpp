#include "ExportImageDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>

namespace tfd::app {

ExportImageDialog::ExportImageDialog(QSize viewSize, bool legendAvailable, QWidget* parent)
    : QDialog(parent),
      m_size(new QComboBox(this)),
      m_legend(new QCheckBox(tr("Colour legend (scalar bar in data units)"), this)),
      m_problem(new QLabel(this)) {
    setWindowTitle(tr("Export Image"));
    setObjectName(QStringLiteral("exportImageDialog"));
    m_size->setObjectName(QStringLiteral("exportImageSize"));
    m_size->setEditable(true);
    m_size->addItems({QStringLiteral("1920x1080"), QStringLiteral("3840x2160"), QStringLiteral("1024x1024"),
                      QStringLiteral("%1x%2").arg(viewSize.width()).arg(viewSize.height())});
    m_legend->setObjectName(QStringLiteral("exportImageLegend"));
    m_legend->setEnabled(legendAvailable);
    if (!legendAvailable) m_legend->setToolTip(tr("Only a 1D transfer function has one colour per value"));
    auto* form = new QFormLayout(this);
    form->addRow(tr("Size (width x height):"), m_size);
    form->addRow(m_legend);
    form->addRow(m_problem);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto check = [this, buttons] {
        const bool ok = imageSize().isValid();
        m_problem->setText(ok ? QString() : tr("\"%1\" is not a size from 1x1 to 16384x16384.").arg(m_size->currentText()));
        buttons->button(QDialogButtonBox::Ok)->setEnabled(ok);
    };
    connect(m_size, &QComboBox::currentTextChanged, this, check);
    check();
}

QSize ExportImageDialog::imageSize() const {
    static const QRegularExpression form(QStringLiteral("^\\s*(\\d+)\\s*[xX]\\s*(\\d+)\\s*$"));
    const auto m = form.match(m_size->currentText());
    const int w = m.captured(1).toInt(), h = m.captured(2).toInt();
    if (!m.hasMatch() || w < 1 || h < 1 || w > 16384 || h > 16384) return {};
    return {w, h};
}

bool ExportImageDialog::legend() const { return m_legend->isEnabled() && m_legend->isChecked(); }

}  // namespace tfd::app
