#include "tfd/HistoryTree.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <functional>
#include <unordered_map>

namespace tfd {

HistoryTree::HistoryTree(QObject* parent) : QObject(parent) {}
HistoryTree::~HistoryTree() = default;

const HistoryNode* HistoryTree::node(int id) const {
    auto it = std::find_if(m_nodes.begin(), m_nodes.end(), [id](const HistoryNode& n) { return n.id == id; });
    return it == m_nodes.end() ? nullptr : &*it;
}

HistoryNode* HistoryTree::mutableNode(int id) { return const_cast<HistoryNode*>(node(id)); }

std::vector<int> HistoryTree::nodeIds() const {
    std::vector<int> out;
    std::function<void(int)> visit = [&](int id) {
        out.push_back(id);
        if (const auto* n = node(id))
            for (int c : n->children) visit(c);
    };
    for (int r : m_roots) visit(r);
    return out;
}

void HistoryTree::setCurrent(int id) {
    if (id != -1 && !node(id)) return;
    if (id == m_current) return;
    m_current = id;
    emit currentChanged(id);
}

int HistoryTree::addNode(int parent, std::shared_ptr<const TransferFunction> tf, QImage snapshot, QString label, int id, QDateTime created) {
    HistoryNode* p = parent == -1 ? nullptr : mutableNode(parent);
    if (parent != -1 && !p) parent = -1;
    if (id == -1 || node(id)) id = m_nextId;
    m_nextId = std::max(m_nextId, id + 1);
    HistoryNode n;
    n.id = id;
    n.parent = parent;
    n.tf = std::move(tf);
    n.snapshot = std::move(snapshot);
    n.label = std::move(label);
    n.created = std::move(created);
    m_nodes.push_back(std::move(n));
    // Re-look the parent up: the push_back may have moved it.
    if (parent != -1)
        mutableNode(parent)->children.push_back(id);
    else
        m_roots.push_back(id);
    emit changed();
    return id;
}

HistoryTree::Branch HistoryTree::takeBranch(int id) {
    Branch b;
    const HistoryNode* root = node(id);
    if (!root) return b;
    b.parent = root->parent;
    b.previousCurrent = m_current;
    std::vector<int>& siblings = b.parent == -1 ? m_roots : mutableNode(b.parent)->children;
    auto pos = std::find(siblings.begin(), siblings.end(), id);
    b.indexInParent = int(pos - siblings.begin());
    siblings.erase(pos);
    std::vector<int> ids;
    std::function<void(int)> collect = [&](int n) {
        ids.push_back(n);
        for (int c : node(n)->children) collect(c);
    };
    collect(id);
    for (int n : ids) b.nodes.push_back(*node(n));
    std::erase_if(m_nodes, [&](const HistoryNode& n) { return std::find(ids.begin(), ids.end(), n.id) != ids.end(); });
    const bool currentRemoved = std::find(ids.begin(), ids.end(), m_current) != ids.end();
    emit changed();
    if (currentRemoved) setCurrent(b.parent);
    return b;
}

void HistoryTree::restoreBranch(const Branch& b) {
    if (b.nodes.empty()) return;
    for (const auto& n : b.nodes) {
        m_nodes.push_back(n);
        m_nextId = std::max(m_nextId, n.id + 1);
    }
    std::vector<int>& siblings = b.parent == -1 ? m_roots : mutableNode(b.parent)->children;
    siblings.insert(siblings.begin() + std::clamp<std::ptrdiff_t>(b.indexInParent, 0, std::ptrdiff_t(siblings.size())), b.nodes.front().id);
    emit changed();
    setCurrent(b.previousCurrent);
}

int HistoryTree::depth(int id) const {
    int d = 0;
    for (const HistoryNode* n = node(id); n && n->parent != -1; n = node(n->parent)) ++d;
    return d;
}

void HistoryTree::clear() {
    m_nodes.clear();
    m_roots.clear();
    m_nextId = 1;
    const bool hadCurrent = m_current != -1;
    m_current = -1;
    emit changed();
    if (hadCurrent) emit currentChanged(-1);
}

QJsonObject HistoryTree::toJson() const {
    QJsonArray nodes;
    for (int id : nodeIds()) {
        const HistoryNode* n = node(id);
        QByteArray png = n->snapshotPng;
        if (png.isEmpty() && !n->snapshot.isNull()) {
            QBuffer buffer(&png);
            buffer.open(QIODevice::WriteOnly);
            n->snapshot.save(&buffer, "PNG");
        }
        nodes.append(QJsonObject{{"id", n->id},
                                 {"parent", n->parent},
                                 {"label", n->label},
                                 {"created", n->created.toString(Qt::ISODateWithMs)},
                                 {"tf", n->tf ? n->tf->toJson() : QJsonObject()},
                                 {"snapshot", QString::fromLatin1(png.toBase64())}});
    }
    return {{"nodes", nodes}, {"current", m_current}};
}

bool HistoryTree::fromJson(const QJsonObject& json, QString* error, QStringList* notes) {
    struct Parsed {
        int id, parent;
        std::shared_ptr<const TransferFunction> tf;
        QImage snapshot;
        QByteArray png;
        QString label;
        QDateTime created;
    };
    std::vector<Parsed> parsed;
    std::unordered_map<int, bool> seen;
    const QJsonArray nodes = json.value("nodes").toArray();
    for (qsizetype i = 0; i < nodes.size(); ++i) {
        const QJsonObject o = nodes[i].toObject();
        const int id = o.value("id").toInt(-1), parent = o.value("parent").toInt(-1);
        if (id < 1 || seen.count(id)) {
            if (error) *error = tr("History node %1 has a missing or repeated id.").arg(i);
            return false;
        }
        // Depth-first order guarantees parents come first.
        if (parent != -1 && !seen.count(parent)) {
            if (error) *error = tr("History node %1 names parent %2, which is not before it.").arg(id).arg(parent);
            return false;
        }
        QString tfError, note;
        auto tf = TransferFunction::fromJsonKeepingUnknown(o.value("tf").toObject(), &tfError, &note);
        if (!tf) {
            if (error) *error = tr("History node %1: %2").arg(id).arg(tfError);
            return false;
        }
        if (!note.isEmpty() && notes) *notes << tr("History node %1: %2").arg(id).arg(note);
        QImage image;
        const QByteArray png = QByteArray::fromBase64(o.value("snapshot").toString().toLatin1());
        if (!png.isEmpty()) image.loadFromData(png, "PNG");
        seen[id] = true;
        parsed.push_back({id, parent, std::move(tf), image, png, o.value("label").toString(),
                          QDateTime::fromString(o.value("created").toString(), Qt::ISODateWithMs)});
    }
    const int current = json.value("current").toInt(-1);
    QSignalBlocker block(this);
    clear();
    for (auto& p : parsed) {
        addNode(p.parent, std::move(p.tf), std::move(p.snapshot), std::move(p.label), p.id, p.created);
        mutableNode(p.id)->snapshotPng = std::move(p.png);
    }
    m_current = seen.count(current) ? current : -1;
    block.unblock();
    emit changed();
    emit currentChanged(m_current);
    return true;
}

}  // namespace tfd
