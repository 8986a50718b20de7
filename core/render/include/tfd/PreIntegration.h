#pragma once
#include "tfd/tfrender_export.h"
// Full pre-integration (Engel, Kraus & Ertl 2001; Roettger et al.): the colour and opacity of a
// ray segment ("slab") of fixed length whose scalar goes linearly from a front to a back value,
// with the self-attenuation inside the slab, for every pair of TF table entries.
//
// Built in O(n^2): for each difference k = |back - front| the slab crosses k elementary intervals
// of length L = length / k; each interval's own colour and transmittance is integrated once (the
// extinction exactly, as it is linear between entries; the emission by midpoint pieces, as many as
// L * tau needs), and the slabs are the windows of k consecutive intervals, composited front to
// back with a two-stack sliding window (associative, no division, so no loss as opacity nears 1).
// Lum, Wilson & Ma (2004) reach O(n^2) by reusing neighbouring entries with an approximation of the
// colour; this way is exact up to the piece integration and as fast for n = 256.

#include "tfd/TransferFunction1D.h"

#include <vector>

namespace tfd {

class TFRENDER_EXPORT FullPreIntegrationTable {
public:
    // `table`: the TF table (opacity per unit length, colour not premultiplied); `length`: the
    // slab length in those units (the renderer's sample distance in voxels).
    static FullPreIntegrationTable build(const std::vector<Rgba>& table, float length);

    int size() const { return m_size; }
    float length() const { return m_length; }
    // Premultiplied colour and opacity of the slab from entry `front` to entry `back`.
    const Rgba& at(int front, int back) const { return m_entries[std::size_t(front) * std::size_t(m_size) + std::size_t(back)]; }
    // Bilinear between entries, for table coordinates in [0, size - 1].
    Rgba lookup(float front, float back) const;
    const std::vector<Rgba>& entries() const { return m_entries; }  // row = front

private:
    int m_size = 0;
    float m_length = 1.f;
    std::vector<Rgba> m_entries;
};

}  // namespace tfd
