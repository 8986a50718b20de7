// Pre-integration table build times (the renderer issue's targets): one full table of 256
// entries (target <= 3 ms) and 36 simplified tables (the gallery's, target <= 20 ms), on a sharp
// TF (the costliest for the full table: opaque entries need the most pieces). Median of 51 runs.
#include "tfd/CpuRenderer.h"
#include "tfd/PreIntegration.h"

#include <QElapsedTimer>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace tfd;

int main() {
    std::vector<Rgba> tf(256, Rgba{0.2f, 0.2f, 0.2f, 0.f});
    for (int i = 40; i < 60; ++i) tf[std::size_t(i)] = {1, 0, 0, 0.9f};
    for (int i = 192; i < 256; ++i) tf[std::size_t(i)] = {0, 0, 1, 0.95f};
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    std::vector<double> full, simplified;
    float sink = 0.f;
    for (int run = 0; run < 51; ++run) {
        QElapsedTimer t;
        t.start();
        const auto table = FullPreIntegrationTable::build(tf, 0.5f);
        full.push_back(double(t.nsecsElapsed()) * 1e-6);
        sink += table.at(10, 200).a;
        t.restart();
        for (int k = 0; k < 36; ++k) sink += preIntegrationTable(tf).back().a;
        simplified.push_back(double(t.nsecsElapsed()) * 1e-6);
    }
    std::printf("full pre-integration table, 256 entries, slab 0.5 voxel: %.2f ms (target <= 3)\n", median(full));
    std::printf("36 simplified tables, 256 entries: %.3f ms (target <= 20)\n", median(simplified));
    return sink > 0.f ? 0 : 1;
}
