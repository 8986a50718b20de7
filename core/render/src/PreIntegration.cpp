#include "tfd/PreIntegration.h"

#include <algorithm>
#include <cmath>

namespace tfd {

namespace {

// A composited ray segment: premultiplied colour and transmittance.
struct Segment {
    double r = 0, g = 0, b = 0, t = 1;
};

// `front` seen first, then `back`.
inline Segment compose(const Segment& front, const Segment& back) {
    return {front.r + front.t * back.r, front.g + front.t * back.g, front.b + front.t * back.b, front.t * back.t};
}

struct Entry {
    double tau, r, g, b;  // extinction per unit length, colour
};

// The segment of length `l` over which the scalar goes linearly from entry a to entry b (adjacent).
// The extinction is linear in between, so the midpoint of each piece integrates it exactly; the
// emission is taken at the piece's midpoint, with enough pieces that each is optically thin.
int pieceCount(const Entry& a, const Entry& b, double l) { return std::clamp(int(std::ceil(l * std::max(a.tau, b.tau) * 6.0)), 1, 64); }

Segment elementary(const Entry& a, const Entry& b, double l) {
    const int pieces = pieceCount(a, b, l);
    const double h = l / pieces;
    Segment out;
    // Per piece, the emission integral of tau * colour (both linear) is exact: the midpoint
    // product plus the covariance term dTau * dColour / 12; attenuation inside the piece scales it
    // by the piece's alpha / (tau h).
    const double dTau = (b.tau - a.tau) / pieces;
    const double dr = (b.r - a.r) / pieces, dg = (b.g - a.g) / pieces, db = (b.b - a.b) / pieces;
    for (int p = 0; p < pieces; ++p) {
        const double u = (p + 0.5) / pieces;
        const double tau = a.tau + (b.tau - a.tau) * u;
        const double transmit = std::exp(-tau * h);
        const double alpha = 1.0 - transmit;
        const double covariance = tau > 0 ? dTau / (12.0 * tau) : 0.0;
        const Segment piece{(a.r + (b.r - a.r) * u + covariance * dr) * alpha, (a.g + (b.g - a.g) * u + covariance * dg) * alpha,
                            (a.b + (b.b - a.b) * u + covariance * db) * alpha, transmit};
        out = compose(out, piece);
    }
    return out;
}

// Composites of every window of k consecutive segments of `seq`, in order: a queue made of two
// stacks, so each window costs O(1) amortised and only ever composes (never divides).
void slidingWindows(const std::vector<Segment>& seq, int k, std::vector<Segment>& out) {
    const int m = int(seq.size());
    out.assign(std::size_t(std::max(0, m - k + 1)), Segment{});
    if (k > m) return;
    std::vector<Segment> frontAgg;  // frontAgg.back(): the oldest element composed with all newer ones in the stack
    Segment backAgg;                // the newer elements, in order
    int backBegin = 0, next = 0;
    auto push = [&] {
        backAgg = compose(backAgg, seq[std::size_t(next)]);
        ++next;
    };
    auto pop = [&] {
        if (frontAgg.empty()) {
            // Move the back stack over: newest first, each composed in front of what is below.
            Segment agg;
            for (int i = next - 1; i >= backBegin; --i) {
                agg = compose(seq[std::size_t(i)], agg);
                frontAgg.push_back(agg);
            }
            backBegin = next;
            backAgg = Segment{};
        }
        frontAgg.pop_back();
    };
    for (int i = 0; i < k; ++i) push();
    auto window = [&] { return frontAgg.empty() ? backAgg : compose(frontAgg.back(), backAgg); };
    out[0] = window();
    for (int q = 1; q + k <= m; ++q) {
        pop();
        push();
        out[std::size_t(q)] = window();
    }
}

Rgba toRgba(const Segment& s) { return {float(s.r), float(s.g), float(s.b), float(1.0 - s.t)}; }

}  // namespace

FullPreIntegrationTable FullPreIntegrationTable::build(const std::vector<Rgba>& table, float length) {
    FullPreIntegrationTable out;
    const int n = int(table.size());
    out.m_size = n;
    out.m_length = length;
    out.m_entries.assign(std::size_t(n) * std::size_t(n), Rgba{});
    if (n == 0) return out;
    std::vector<Entry> e(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const Rgba& c = table[std::size_t(i)];
        e[std::size_t(i)] = {-std::log(1.0 - std::min(double(c.a), 0.99999)), c.r, c.g, c.b};
    }
    const double d = length;
    // Front == back: constant extinction over the whole slab.
    for (int i = 0; i < n; ++i) {
        const double transmit = std::exp(-e[std::size_t(i)].tau * d);
        const double alpha = 1.0 - transmit;
        out.m_entries[std::size_t(i) * std::size_t(n) + std::size_t(i)] = toRgba(
            {e[std::size_t(i)].r * alpha, e[std::size_t(i)].g * alpha, e[std::size_t(i)].b * alpha, transmit});
    }
    std::vector<Segment> up(std::size_t(std::max(0, n - 1))), down(up.size()), windows;
    for (int k = 1; k < n; ++k) {
        const double l = d / k;
        for (int m = 0; m + 1 < n; ++m) {
            const Entry &lower = e[std::size_t(m)], &upper = e[std::size_t(m + 1)];
            up[std::size_t(m)] = elementary(lower, upper, l);
            // Descending rays meet the intervals from the top (down[q] runs from entry n-1-q to
            // n-2-q). An interval thin enough for one piece is the same segment both ways (the
            // midpoint and the covariance term do not depend on the direction): no second exp.
            down[std::size_t(n - 2 - m)] = pieceCount(lower, upper, l) == 1 ? up[std::size_t(m)] : elementary(upper, lower, l);
        }
        slidingWindows(up, k, windows);
        for (int q = 0; q + k < n; ++q) out.m_entries[std::size_t(q) * std::size_t(n) + std::size_t(q + k)] = toRgba(windows[std::size_t(q)]);
        slidingWindows(down, k, windows);
        for (int q = 0; q + k < n; ++q) {
            const int front = n - 1 - q;
            out.m_entries[std::size_t(front) * std::size_t(n) + std::size_t(front - k)] = toRgba(windows[std::size_t(q)]);
        }
    }
    return out;
}

Rgba FullPreIntegrationTable::lookup(float front, float back) const {
    if (m_size == 0) return {};
    const float maxIndex = float(m_size - 1);
    front = std::clamp(front, 0.f, maxIndex);
    back = std::clamp(back, 0.f, maxIndex);
    const int f0 = std::min(int(front), m_size - 2 < 0 ? 0 : m_size - 2), b0 = std::min(int(back), m_size - 2 < 0 ? 0 : m_size - 2);
    const int f1 = std::min(f0 + 1, m_size - 1), b1 = std::min(b0 + 1, m_size - 1);
    const float u = front - float(f0), v = back - float(b0);
    auto mix = [](const Rgba& a, const Rgba& b, float t) {
        return Rgba{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t, a.a + (b.a - a.a) * t};
    };
    return mix(mix(at(f0, b0), at(f0, b1), v), mix(at(f1, b0), at(f1, b1), v), u);
}

}  // namespace tfd
