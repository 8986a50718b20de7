#pragma once
// Volumes the benchmarks share: the sample phantom resampled to the sizes the issues name.

#include "tfd/Volume.h"

#include <QString>

#include <algorithm>
#include <cmath>
#include <memory>

namespace tfd::bench {

// The phantom resampled (trilinear) to any grid and type: real structure at benchmark sizes.
inline std::shared_ptr<Volume> resampled(const Volume& src, Volume::Dimensions d, ScalarType type) {
    auto v = std::make_shared<Volume>(d);
    auto& f = v->addField(QStringLiteral("density"), type);
    const auto& s = src.dimensions();
    const ScalarField& in = src.primary();
    const double lo = in.range().min, span = in.range().span();
    for (int z = 0; z < d[2]; ++z) {
        const double fz = (z + 0.5) * s[2] / d[2] - 0.5;
        const int z0 = std::clamp(int(fz), 0, s[2] - 2);
        const double tz = std::clamp(fz - z0, 0.0, 1.0);
        for (int y = 0; y < d[1]; ++y) {
            const double fy = (y + 0.5) * s[1] / d[1] - 0.5;
            const int y0 = std::clamp(int(fy), 0, s[1] - 2);
            const double ty = std::clamp(fy - y0, 0.0, 1.0);
            for (int x = 0; x < d[0]; ++x) {
                const double fx = (x + 0.5) * s[0] / d[0] - 0.5;
                const int x0 = std::clamp(int(fx), 0, s[0] - 2);
                const double tx = std::clamp(fx - x0, 0.0, 1.0);
                auto at = [&](int a, int b, int c) { return in.value(src.index(x0 + a, y0 + b, z0 + c)); };
                const double c00 = at(0, 0, 0) * (1 - tx) + at(1, 0, 0) * tx, c10 = at(0, 1, 0) * (1 - tx) + at(1, 1, 0) * tx;
                const double c01 = at(0, 0, 1) * (1 - tx) + at(1, 0, 1) * tx, c11 = at(0, 1, 1) * (1 - tx) + at(1, 1, 1) * tx;
                const double value = (c00 * (1 - ty) + c10 * ty) * (1 - tz) + (c01 * (1 - ty) + c11 * ty) * tz;
                const std::size_t i = v->index(x, y, z);
                if (type == ScalarType::UInt8)
                    f.as<std::uint8_t>()[i] = std::uint8_t(std::lround((value - lo) / span * 255.0));
                else
                    f.as<std::int16_t>()[i] = std::int16_t(std::lround(value));
            }
        }
    }
    f.invalidateStatistics();
    return v;
}

}  // namespace tfd::bench
