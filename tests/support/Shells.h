#pragma once
// The visibility tests' scene (1D and 2D), known by construction: two nested spherical shells and a TF that
// makes both opaque.
#include "tfd/TransferFunction1D.h"
#include "tfd/Volume.h"

#include <cmath>
#include <memory>

namespace tfd::test::shells {

constexpr double kOuter = 100.0, kInner = 200.0;

// Two concentric spherical shells of different values in a 64^3 grid: the outer one (radius 22 to
// 26 voxels, value 100) encloses the inner one (radius 9 to 13, value 200).
inline std::shared_ptr<Volume> nestedShells() {
    const int n = 64;
    auto v = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
    auto* data = v->addField(QStringLiteral("value"), ScalarType::Int16).as<std::int16_t>();
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double r = std::sqrt(std::pow(x - 31.5, 2) + std::pow(y - 31.5, 2) + std::pow(z - 31.5, 2));
                data[v->index(x, y, z)] = std::int16_t(r >= 22 && r <= 26 ? kOuter : r >= 9 && r <= 13 ? kInner : 0);
            }
    return v;
}

// Opaque blue at the outer shell's value, red at the inner's.
inline TransferFunction1D shellsTf() {
    TransferFunction1D tf(ValueRange{0, 250});
    tf.setPoints({{70, {0.2f, 0.3f, 1.f, 0.f}},
                  {100, {0.2f, 0.3f, 1.f, 0.9f}},
                  {130, {0.2f, 0.3f, 1.f, 0.f}},
                  {170, {1.f, 0.1f, 0.1f, 0.f}},
                  {200, {1.f, 0.1f, 0.1f, 0.9f}},
                  {230, {1.f, 0.1f, 0.1f, 0.f}}});
    return tf;
}

}  // namespace tfd::test::shells
