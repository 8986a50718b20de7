#include "WorkspaceLayout.h"

#include <QDockWidget>
#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QMainWindow>
#include <QToolButton>
#include <QVBoxLayout>

namespace tfd::app {

namespace {
// Shares of the window the dock areas take by default: the view keeps half the width or more.
constexpr double kLeftShare = 0.24, kRightShare = 0.22, kBottomShare = 0.30;
const QString kDockPrefix = QStringLiteral("dock_");
}  // namespace

WorkspaceLayout::WorkspaceLayout(QMainWindow* window, QWidget* view)
    : m_window(window), m_banner(new QFrame), m_bannerText(new QLabel), m_bannerButtons(new QHBoxLayout) {
    auto* centre = new QWidget(window);
    centre->setObjectName(QStringLiteral("centralArea"));
    auto* layout = new QVBoxLayout(centre);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_banner->setParent(centre);
    m_banner->setObjectName(QStringLiteral("workspaceBanner"));
    m_banner->setFrameShape(QFrame::StyledPanel);
    m_banner->setStyleSheet(QStringLiteral("#workspaceBanner { background: #2b4a6f; } #workspaceBanner QLabel { color: white; }"));
    auto* row = new QHBoxLayout(m_banner);
    row->setContentsMargins(8, 4, 8, 4);
    m_bannerText->setParent(m_banner);
    m_bannerText->setWordWrap(true);
    row->addWidget(m_bannerText, 1);
    row->addLayout(m_bannerButtons);
    m_banner->hide();
    layout->addWidget(m_banner);
    layout->addWidget(view, 1);
    window->setCentralWidget(centre);
}

void WorkspaceLayout::applyDefaultSizes() {
    QList<QDockWidget*> left, right, bottom;
    for (QDockWidget* dock : m_window->findChildren<QDockWidget*>()) {
        if (dock->isFloating() || dock->isHidden()) continue;
        switch (m_window->dockWidgetArea(dock)) {
            case Qt::LeftDockWidgetArea: left << dock; break;
            case Qt::RightDockWidgetArea: right << dock; break;
            case Qt::BottomDockWidgetArea: bottom << dock; break;
            default: break;
        }
    }
    const int w = m_window->width(), h = m_window->height();
    auto sized = [](const QList<QDockWidget*>& docks, int size) {
        QList<int> sizes;
        for (int i = 0; i < docks.size(); ++i) sizes << size;
        return sizes;
    };
    if (!left.isEmpty()) m_window->resizeDocks(left, sized(left, int(kLeftShare * w)), Qt::Horizontal);
    if (!right.isEmpty()) m_window->resizeDocks(right, sized(right, int(kRightShare * w)), Qt::Horizontal);
    if (!bottom.isEmpty()) m_window->resizeDocks(bottom, sized(bottom, int(kBottomShare * h)), Qt::Vertical);
}

void WorkspaceLayout::captureDefault() {
    applyDefaultSizes();
    m_default = m_window->saveState();
}

void WorkspaceLayout::resetLayout() {
    m_beforeFocus.reset();
    if (!m_default.isEmpty()) m_window->restoreState(m_default);
    for (QDockWidget* dock : m_window->findChildren<QDockWidget*>())
        if (dock->objectName() != QLatin1String("dock_undo_history")) dock->show();
    applyDefaultSizes();
}

void WorkspaceLayout::focusPanels(const QStringList& front, const QStringList& hidden) {
    if (!m_beforeFocus) m_beforeFocus = m_window->saveState();
    // A hidden panel gives up its place: the docks tabbed with it go too, so the view grows.
    for (const QString& id : hidden)
        if (auto* dock = m_window->findChild<QDockWidget*>(kDockPrefix + id)) {
            for (QDockWidget* sibling : m_window->tabifiedDockWidgets(dock)) sibling->hide();
            dock->hide();
        }
    // The panels asked for all in front: those tabbed together are put side by side.
    QDockWidget* previous = nullptr;
    QList<QDockWidget*> sideBySide;
    for (const QString& id : front) {
        auto* dock = m_window->findChild<QDockWidget*>(kDockPrefix + id);
        if (!dock) continue;
        dock->show();
        if (previous && m_window->tabifiedDockWidgets(previous).contains(dock)) {
            // A tabbed dock cannot be split: take it out of the tabs first.
            const Qt::DockWidgetArea area = m_window->dockWidgetArea(previous);
            m_window->removeDockWidget(dock);
            m_window->addDockWidget(area, dock, area == Qt::BottomDockWidgetArea || area == Qt::TopDockWidgetArea ? Qt::Horizontal : Qt::Vertical);
            dock->show();
            if (sideBySide.isEmpty()) sideBySide << previous;
            sideBySide << dock;
        }
        dock->raise();
        previous = dock;
    }
    if (sideBySide.size() > 1) {
        const Qt::DockWidgetArea area = m_window->dockWidgetArea(sideBySide.front());
        const bool across = area == Qt::BottomDockWidgetArea || area == Qt::TopDockWidgetArea;
        const int share = (across ? m_window->width() : m_window->height()) / int(sideBySide.size());
        m_window->resizeDocks(sideBySide, QList<int>(sideBySide.size(), share), across ? Qt::Horizontal : Qt::Vertical);
    }
}

void WorkspaceLayout::restoreLayout() {
    if (!m_beforeFocus) return;
    m_window->restoreState(*m_beforeFocus);
    m_beforeFocus.reset();
}

void WorkspaceLayout::showBanner(const QString& message, const QList<QAction*>& actions) {
    while (QLayoutItem* item = m_bannerButtons->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    m_bannerText->setText(message);
    for (QAction* action : actions) {
        auto* button = new QToolButton(m_banner);
        button->setDefaultAction(action);
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        m_bannerButtons->addWidget(button);
    }
    m_banner->setVisible(!message.isEmpty());
}

}  // namespace tfd::app
