#pragma once
// The thesis's persistent history tree: saved TFs, each with a snapshot of its rendering, as a
// tree (saving adds a child of the current node). It is not the undo stack: the undo stack
// records edits, this records what the user chose to keep. The document's tree changes only
// through the commands in Commands.h (Document hands it out read-only), so that every change is
// undoable too.

#include "tfd/TransferFunction.h"

#include <QDateTime>
#include <QImage>
#include <QObject>

#include <memory>
#include <vector>

namespace tfd {

struct HistoryNode {
    int id = -1;
    int parent = -1;  // -1 for a root
    std::vector<int> children;
    std::shared_ptr<const TransferFunction> tf;
    QImage snapshot;
    QByteArray snapshotPng;  // the snapshot as a session stored it: written back byte for byte
    QString label;
    QDateTime created;
};

class TFCORE_EXPORT HistoryTree : public QObject {
    Q_OBJECT
public:
    explicit HistoryTree(QObject* parent = nullptr);
    ~HistoryTree() override;

    // A removed subtree with what is needed to put it back exactly where it was.
    struct Branch {
        std::vector<HistoryNode> nodes;  // nodes[0] is the branch root
        int parent = -1;
        int indexInParent = 0;
        int previousCurrent = -1;
    };

    int size() const { return int(m_nodes.size()); }
    bool isEmpty() const { return m_nodes.empty(); }
    const HistoryNode* node(int id) const;
    const std::vector<int>& roots() const { return m_roots; }
    std::vector<int> nodeIds() const;  // in depth-first order
    int currentId() const { return m_current; }
    void setCurrent(int id);  // -1 clears

    // Adds a node under `parent` (-1: a new root). `id` -1 allocates a fresh id; a given id is
    // reused (redo puts a node back under the id it had). Returns the node's id.
    int addNode(int parent, std::shared_ptr<const TransferFunction> tf, QImage snapshot, QString label, int id = -1,
                QDateTime created = QDateTime::currentDateTimeUtc());
    Branch takeBranch(int id);
    void restoreBranch(const Branch& branch);
    int depth(int id) const;
    void clear();

    // Snapshots are stored as base64 PNG. fromJson leaves the tree unchanged on failure; nodes
    // whose TF kind no loaded plugin provides are kept as they are, each with a note.
    QJsonObject toJson() const;
    bool fromJson(const QJsonObject& json, QString* error, QStringList* notes = nullptr);

signals:
    void changed();
    void currentChanged(int id);

private:
    HistoryNode* mutableNode(int id);
    std::vector<HistoryNode> m_nodes;  // unordered; lookups are by id (trees stay small)
    std::vector<int> m_roots;
    int m_current = -1;
    int m_nextId = 1;
};

}  // namespace tfd
