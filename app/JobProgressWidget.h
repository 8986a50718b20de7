#pragma once
// The status bar's view of background jobs: a progress bar for the newest running job, the count
// of others, and a cancel button that cancels them all.

#include <QWidget>

#include <map>

class QLabel;
class QProgressBar;
class QToolButton;

namespace tfd {
class JobRunner;
struct JobOutcome;
}  // namespace tfd

namespace tfd::app {

class JobProgressWidget : public QWidget {
    Q_OBJECT
public:
    explicit JobProgressWidget(JobRunner* jobs, QWidget* parent = nullptr);

private:
    void refresh();
    JobRunner* m_jobs;
    std::map<int, std::pair<QString, double>> m_active;  // id -> (title, fraction)
    QLabel* m_label;
    QProgressBar* m_bar;
    QToolButton* m_cancel;
};

}  // namespace tfd::app
