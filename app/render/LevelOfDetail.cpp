#include "LevelOfDetail.h"

#include <algorithm>
#include <cmath>

namespace tfd::gl {

LevelOfDetail::Reduction LevelOfDetail::reduction() const {
    const double rootQ = std::sqrt(m_quality);
    return {float(std::clamp(std::sqrt(rootQ), 0.1, 1.0)), float(std::clamp(1.0 / rootQ, 1.0, 16.0))};
}

void LevelOfDetail::setTargetMs(double ms) { m_targetMs = std::max(1.0, ms); }

void LevelOfDetail::measured(double ms) {
    if (!(ms > 0.0) || !std::isfinite(ms)) return;
    m_fullMs = ms / m_quality;
    const double wanted = std::clamp(m_targetMs / m_fullMs, kMinQuality, 1.0);
    // Half way there in the log; within 5 % of it, there.
    const double next = std::sqrt(m_quality * wanted);
    m_quality = std::clamp(std::abs(std::log(next / wanted)) < std::log(1.05) ? wanted : next, kMinQuality, 1.0);
}

}  // namespace tfd::gl
