#include "FieldSelector.h"

#include "tfd/Document.h"

#include <QComboBox>
#include <QLabel>

namespace tfd::app {

FieldSelector::FieldSelector(Document& document, QWidget* parent) : QToolBar(tr("Field"), parent), m_doc(document) {
    setObjectName(QStringLiteral("fieldToolBar"));
    setMovable(false);
    m_fields = new QComboBox(this);
    m_fields->setObjectName(QStringLiteral("fieldSelector"));
    m_fields->setToolTip(tr("The field the transfer function, its histogram, boundary emphasis, the slice views and the probe use"));
    addWidget(new QLabel(tr(" Field "), this));
    addWidget(m_fields);
    connect(&m_doc, &Document::volumeChanged, this, &FieldSelector::refill);
    connect(&m_doc, &Document::viewStateChanged, this, [this] {
        if (m_fields->currentIndex() == m_doc.activeField()) return;
        const QSignalBlocker block(m_fields);
        m_fields->setCurrentIndex(m_doc.activeField());
    });
    connect(m_fields, &QComboBox::activated, this, [this](int field) { m_doc.setActiveField(field); });
    refill();
}

void FieldSelector::refill() {
    const QSignalBlocker block(m_fields);
    m_fields->clear();
    const auto& volume = m_doc.volume();
    const int n = volume ? volume->fieldCount() : 0;
    for (int f = 0; f < n; ++f) m_fields->addItem(volume->field(f).name().isEmpty() ? tr("field %1").arg(f) : volume->field(f).name());
    m_fields->setCurrentIndex(m_doc.activeField());
    setVisible(n > 1);
}

}  // namespace tfd::app
