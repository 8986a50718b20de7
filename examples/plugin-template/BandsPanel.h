#pragma once
// The example's panel: the bands of the active bands TF in a table (centre, width, colour,
// opacity), each change one undoable edit of the document's TF.
#include "BandsTransferFunction.h"

#include <QWidget>

class QLabel;
class QPushButton;
class QTableWidget;

namespace example {

class BandsPanel : public QWidget {
    Q_OBJECT
public:
    BandsPanel(tfd::PluginContext& context, QWidget* parent = nullptr);

private:
    const BandsTransferFunction* current() const;
    void refresh();
    void startNew();
    void addBand();
    void removeBand();
    void commit(std::vector<Band> bands, const QString& text, tfd::EditPhase phase = tfd::EditPhase::Single);

    tfd::PluginContext& m_context;
    QTableWidget* m_table = nullptr;
    QLabel* m_status = nullptr;
    QPushButton* m_add = nullptr;
    QPushButton* m_remove = nullptr;
    bool m_refreshing = false;
};

}  // namespace example
