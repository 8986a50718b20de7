#pragma once
// The field everything works on (a multivariate volume's field, an RGB image's channel), as a
// toolbar: shown only when the volume has several; choosing one is an undoable step (and a 1D TF
// over it). It follows the document, whoever changes the field (undo, a session).

#include <QToolBar>

class QComboBox;

namespace tfd {
class Document;
}

namespace tfd::app {

class FieldSelector : public QToolBar {
    Q_OBJECT
public:
    FieldSelector(Document& document, QWidget* parent);

private:
    void refill();

    Document& m_doc;
    QComboBox* m_fields;
};

}  // namespace tfd::app
