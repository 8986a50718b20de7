#include "JobProgressWidget.h"

#include "tfd/JobRunner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

namespace tfd::app {

JobProgressWidget::JobProgressWidget(JobRunner* jobs, QWidget* parent)
    : QWidget(parent), m_jobs(jobs), m_label(new QLabel(this)), m_bar(new QProgressBar(this)), m_cancel(new QToolButton(this)) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_label);
    layout->addWidget(m_bar);
    layout->addWidget(m_cancel);
    m_bar->setRange(0, 100);
    m_bar->setMaximumWidth(180);
    m_cancel->setText(tr("Cancel"));
    m_cancel->setToolTip(tr("Cancel the running background work"));
    connect(m_cancel, &QToolButton::clicked, m_jobs, &JobRunner::cancelAll);
    connect(m_jobs, &JobRunner::jobStarted, this, [this](int id, const QString& title) {
        m_active[id] = {title, 0.0};
        refresh();
    });
    connect(m_jobs, &JobRunner::jobProgress, this, [this](int id, double f) {
        if (auto it = m_active.find(id); it != m_active.end()) it->second.second = f;
        refresh();
    });
    connect(m_jobs, &JobRunner::jobFinished, this, [this](int id, const JobOutcome&) {
        m_active.erase(id);
        refresh();
    });
    refresh();
}

void JobProgressWidget::refresh() {
    setVisible(!m_active.empty());
    if (m_active.empty()) return;
    const auto& [title, fraction] = m_active.rbegin()->second;
    const int others = int(m_active.size()) - 1;
    m_label->setText(others > 0 ? tr("%1 (+%n more)", nullptr, others).arg(title) : title);
    m_bar->setValue(int(fraction * 100.0));
}

}  // namespace tfd::app
