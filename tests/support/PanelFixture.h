#pragma once
// One plugin panel over a real document model, as the shell would host it: a document holding
// `volume`, a job runner, the host context, and the panel. Suites derive from it to add their
// gestures; the panel is shown by them once it is set up. On the way out the panel goes first and
// every background job is cancelled and waited for, so no job outlives the document it reads.
#include "tfd/Document.h"
#include "tfd/HostContext.h"
#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <QSize>
#include <QString>

#include <memory>

namespace tfd::test {

template <class Panel>
struct PanelFixture {
    Document doc;
    JobRunner jobs;
    HostContext context{doc, jobs};
    std::unique_ptr<Panel> panel;

    PanelFixture(std::shared_ptr<Volume> volume, const QString& source, QSize size) {
        doc.setVolume(std::move(volume), source);
        panel = std::make_unique<Panel>(context);
        panel->resize(size);
    }
    ~PanelFixture() {
        panel.reset();
        jobs.cancelAll();
        jobs.waitForDone();
    }
    PanelFixture(const PanelFixture&) = delete;
    PanelFixture& operator=(const PanelFixture&) = delete;
};

}  // namespace tfd::test
