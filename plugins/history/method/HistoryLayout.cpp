#include "HistoryLayout.h"

#include <functional>

namespace tfd::history {

std::map<int, QPointF> layoutHistoryTree(const HistoryTree& tree) {
    std::map<int, QPointF> pos;
    double nextColumn = 0.0;
    std::function<double(int, int)> place = [&](int id, int depth) {
        const HistoryNode* n = tree.node(id);
        double column;
        if (!n || n->children.empty()) {
            column = nextColumn;
            nextColumn += 1.0;
        } else {
            const double first = place(n->children.front(), depth + 1);
            double last = first;
            for (std::size_t i = 1; i < n->children.size(); ++i) last = place(n->children[i], depth + 1);
            column = 0.5 * (first + last);
        }
        pos[id] = QPointF(column, depth);
        return column;
    };
    for (int root : tree.roots()) place(root, 0);
    return pos;
}

}  // namespace tfd::history
