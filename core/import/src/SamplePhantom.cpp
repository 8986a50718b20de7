#include "tfd/SamplePhantom.h"

#include "tfd/Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tfd {

namespace {

struct P {
    double x, y, z;
};

// Signed-distance approximations, negative inside, in normalised units.
double ellipsoid(P p, P c, P r) {
    const double qx = (p.x - c.x) / r.x, qy = (p.y - c.y) / r.y, qz = (p.z - c.z) / r.z;
    const double k0 = std::sqrt(qx * qx + qy * qy + qz * qz);
    const double k1 = std::sqrt(qx * qx / (r.x * r.x) + qy * qy / (r.y * r.y) + qz * qz / (r.z * r.z));
    return k1 > 1e-12 ? k0 * (k0 - 1.0) / k1 : -std::min({r.x, r.y, r.z});
}

double sphericalShell(P p, P c, double radius, double thickness) {
    const double d = std::sqrt((p.x - c.x) * (p.x - c.x) + (p.y - c.y) * (p.y - c.y) + (p.z - c.z) * (p.z - c.z));
    return std::abs(d - radius) - 0.5 * thickness;
}

double cylinderZ(P p, double cx, double cy, double radius, double halfLength) {
    const double radial = std::hypot(p.x - cx, p.y - cy) - radius;
    const double axial = std::abs(p.z) - halfLength;
    return std::max(radial, axial);
}

// Fraction of a Gaussian-blurred step covered at signed distance d.
double coverage(double d, double sigma) { return 0.5 * std::erfc(d / (std::sqrt(2.0) * sigma)); }

// The regions in the order they are painted (a later one covers an earlier one).
struct Region {
    double (*distance)(P);
    double material;
};
const Region kRegions[] = {
    {[](P p) {
         return ellipsoid(p, {0, 0, 0}, {0.88, 0.72, 0.92});
     },
     SamplePhantom::kFat},
    {[](P p) {
         return ellipsoid(p, {0, 0, 0}, {0.80, 0.64, 0.86});
     },
     SamplePhantom::kSoftTissue},
    {[](P p) {
         return ellipsoid(p, {-0.36, -0.02, 0.18}, {0.22, 0.30, 0.36});
     },
     SamplePhantom::kLung},
    {[](P p) { return cylinderZ(p, 0.0, 0.46, 0.09, 0.78); }, SamplePhantom::kSpine},
    {[](P p) { return cylinderZ(p, 0.16, -0.26, 0.05, 0.80); }, SamplePhantom::kVessel},
    {[](P p) {
         return sphericalShell(p, {0.30, 0.12, -0.40}, 0.28, 0.05);
     },
     SamplePhantom::kShell},
    {[](P p) {
         return ellipsoid(p, {0.30, 0.12, -0.40}, {0.255, 0.255, 0.255});
     },
     SamplePhantom::kBrain},
};

double phantom(P p, double sigma) {
    double v = SamplePhantom::kAir;
    for (const Region& r : kRegions) v += (r.material - v) * coverage(r.distance(p), sigma);
    return v;
}

// Deterministic per-voxel noise in [-1, 1] (a integer hash, so every platform agrees).
double noise(std::uint32_t i) {
    i ^= i >> 16;
    i *= 0x7feb352dU;
    i ^= i >> 15;
    i *= 0x846ca68bU;
    i ^= i >> 16;
    return double(i & 0xffffU) / 32767.5 - 1.0;
}

}  // namespace

double SamplePhantom::materialAt(double x, double y, double z) {
    double material = kAir;
    for (const Region& r : kRegions)
        if (r.distance({x, y, z}) < 0.0) material = r.material;
    return material;
}

double SamplePhantom::valueAt(double x, double y, double z, int size) { return phantom({x, y, z}, kBlurVoxels * 2.0 / size); }

std::shared_ptr<Volume> SamplePhantom::create(int size) {
    size = std::clamp(size, 8, 1024);
    auto volume = std::make_shared<Volume>(Volume::Dimensions{size, size, size});
    volume->description = QStringLiteral("TF Designer sample phantom (%1^3, CT-like, HU)").arg(size);
    volume->modality = QStringLiteral("CT");
    volume->setOrigin({-0.5 * (size - 1), -0.5 * (size - 1), -0.5 * (size - 1)});
    ScalarField& field = volume->addField(QStringLiteral("density"), ScalarType::Int16);
    std::int16_t* out = field.as<std::int16_t>();
    const double sigma = kBlurVoxels * 2.0 / size;
    detail::parallelFor(size, detail::threadCount(), [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    auto n = [size](int i) { return (2.0 * i + 1.0) / size - 1.0; };
                    const std::size_t idx = volume->index(x, y, z);
                    const double v = phantom({n(x), n(y), n(z)}, sigma) + 4.0 * noise(std::uint32_t(idx));
                    out[idx] = static_cast<std::int16_t>(std::lround(std::clamp(v, -1024.0, 3071.0)));
                }
    });
    field.invalidateStatistics();
    return volume;
}

}  // namespace tfd
