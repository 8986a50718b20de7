#pragma once
// tfdesigner-cli bench-render: frames per second of the GL back-ends on a fixed, rotating camera
// (perspective, 30 degree view angle, the bounding sphere just fitting), with the time from a TF
// edit to the updated frame and the pre-integration table times. Needs a GL context (Xvfb).

#include <QStringList>

namespace cli {

int commandBenchRender(const QStringList& arguments);

}  // namespace cli
