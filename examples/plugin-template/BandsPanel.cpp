#include "BandsPanel.h"

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

namespace example {

BandsPanel::BandsPanel(tfd::PluginContext& context, QWidget* parent) : QWidget(parent), m_context(context) {
    setObjectName(QStringLiteral("bandsPanel"));
    auto* layout = new QVBoxLayout(this);
    auto* buttons = new QHBoxLayout;
    auto* start = new QPushButton(tr("New Bands TF"), this);
    start->setObjectName(QStringLiteral("bandsNew"));
    m_add = new QPushButton(tr("Add Band"), this);
    m_remove = new QPushButton(tr("Remove Band"), this);
    for (QPushButton* b : {start, m_add, m_remove}) buttons->addWidget(b);
    buttons->addStretch();
    layout->addLayout(buttons);
    m_table = new QTableWidget(0, 4, this);
    m_table->setObjectName(QStringLiteral("bandsTable"));
    m_table->setHorizontalHeaderLabels({tr("Centre"), tr("Width"), tr("Colour"), tr("Opacity")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    layout->addWidget(m_table, 1);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    connect(start, &QPushButton::clicked, this, &BandsPanel::startNew);
    connect(m_add, &QPushButton::clicked, this, &BandsPanel::addBand);
    connect(m_remove, &QPushButton::clicked, this, &BandsPanel::removeBand);
    connect(&m_context.document(), &tfd::Document::transferFunctionChanged, this, &BandsPanel::refresh);
    refresh();
}

const BandsTransferFunction* BandsPanel::current() const {
    return dynamic_cast<const BandsTransferFunction*>(&m_context.document().transferFunction());
}

void BandsPanel::commit(std::vector<Band> bands, const QString& text, tfd::EditPhase phase) {
    if (const BandsTransferFunction* tf = current())
        m_context.document().editTransferFunction(std::make_unique<BandsTransferFunction>(tf->withBands(std::move(bands))), text, phase);
}

void BandsPanel::startNew() {
    const auto& volume = m_context.document().volume();
    if (!volume) return;
    const tfd::ValueRange r = volume->primary().range();
    const Band band{r.min + 0.6 * r.span(), 0.1 * r.span(), QColor(240, 200, 150), 0.6f};
    m_context.document().editTransferFunction(std::make_unique<BandsTransferFunction>(r, std::vector<Band>{band}), tr("New bands TF"));
}

void BandsPanel::addBand() {
    const BandsTransferFunction* tf = current();
    if (!tf) return;
    std::vector<Band> bands = tf->bands();
    const tfd::ValueRange r = tf->range();
    bands.push_back({r.min + 0.3 * r.span(), 0.1 * r.span(), QColor(120, 170, 255), 0.4f});
    commit(std::move(bands), tr("Add band"));
}

void BandsPanel::removeBand() {
    const BandsTransferFunction* tf = current();
    const int row = m_table->currentRow();
    if (!tf || row < 0 || row >= int(tf->bands().size())) return;
    std::vector<Band> bands = tf->bands();
    bands.erase(bands.begin() + row);
    commit(std::move(bands), tr("Remove band"));
}

void BandsPanel::refresh() {
    const BandsTransferFunction* tf = current();
    m_add->setEnabled(tf);
    m_remove->setEnabled(tf && !tf->bands().empty());
    m_status->setText(tf ? tr("%n band(s) over [%1, %2].", nullptr, int(tf->bands().size())).arg(tf->range().min).arg(tf->range().max)
                         : tr("The active transfer function is not a bands TF: New Bands TF starts one."));
    m_refreshing = true;
    m_table->setRowCount(tf ? int(tf->bands().size()) : 0);
    for (int row = 0; tf && row < int(tf->bands().size()); ++row) {
        const Band& b = tf->bands()[std::size_t(row)];
        auto spin = [&](int column, double value, double lo, double hi, auto apply) {
            auto* box = new QDoubleSpinBox(m_table);
            box->setRange(lo, hi);
            box->setDecimals(column == 3 ? 2 : 1);
            box->setSingleStep(column == 3 ? 0.05 : (hi - lo) / 100.0);
            box->setValue(value);
            connect(box, &QDoubleSpinBox::valueChanged, this, [this, row, apply](double v) {
                if (m_refreshing || !current()) return;
                std::vector<Band> bands = current()->bands();
                apply(bands[std::size_t(row)], v);
                commit(std::move(bands), tr("Edit band"));
            });
            m_table->setCellWidget(row, column, box);
        };
        const tfd::ValueRange r = tf->range();
        spin(0, b.centre, r.min, r.max, [](Band& x, double v) { x.centre = v; });
        spin(1, b.width, r.span() / 1000.0, r.span(), [](Band& x, double v) { x.width = v; });
        spin(3, b.opacity, 0.0, 1.0, [](Band& x, double v) { x.opacity = float(v); });
        auto* colour = new QToolButton(m_table);
        QPixmap swatch(16, 16);
        swatch.fill(b.colour);
        colour->setIcon(QIcon(swatch));
        connect(colour, &QToolButton::clicked, this, [this, row] {
            if (!current()) return;
            std::vector<Band> bands = current()->bands();
            const QColor c = QColorDialog::getColor(bands[std::size_t(row)].colour, this, tr("Band colour"));
            if (!c.isValid()) return;
            bands[std::size_t(row)].colour = c;
            commit(std::move(bands), tr("Band colour"));
        });
        m_table->setCellWidget(row, 2, colour);
    }
    m_refreshing = false;
}

}  // namespace example
