#pragma once
// While the user drags, frames must come at an interactive rate (20 per second by default), as
// VTK's LOD does it: the frame's cost is measured, and the next reduced frame takes the share of
// samples and pixels that brings it to the target. Full quality follows at rest.
//
// Cost model: a frame's time is proportional to pixels x samples per ray, that is to
// resolution^2 / step. A quality q in (0, 1] is the fraction of the full frame's cost; it is split
// evenly between resolution (r^2 = sqrt(q)) and samples (step x 1 / sqrt(q)).

namespace tfd::gl {

class LevelOfDetail {
public:
    // 45 ms, to hold 20 frames a second: the controller settles within 5 % either side of its aim
    // (aimed at 50 ms, the 512 x 512 x 1500 CT rotated at 19.2 fps).
    explicit LevelOfDetail(double targetMs = 45.0) : m_targetMs(targetMs) {}

    struct Reduction {
        float resolutionScale = 1.f;  // of the view's pixels, per axis
        float stepFactor = 1.f;       // times the sample distance
    };

    // What the next interactive frame draws with.
    Reduction reduction() const;
    double quality() const { return m_quality; }
    double targetMs() const { return m_targetMs; }
    void setTargetMs(double ms);
    // A reduced frame took `ms` at the current quality: the next one aims at the target. Smoothed
    // (half way, in the log) so one slow frame does not make the next one coarse.
    void measured(double ms);
    // The estimated time of a full-quality frame, from the last measurements (0: none yet).
    double fullFrameMs() const { return m_fullMs; }

    // r >= 0.25, step x 16 at most. 1/64 (r >= 0.35, step x 8) held the 512 x 512 x 1500 CT to
    // 10 fps shaded under llvmpipe (the shader's central differences; issue 24): the floor is what
    // a rotation of a clinical scan needs, and full quality follows at rest.
    static constexpr double kMinQuality = 1.0 / 256.0;

private:
    double m_targetMs;
    double m_quality = 1.0 / 16.0;  // before any measurement: what the fixed rule used to draw
    double m_fullMs = 0.0;
};

}  // namespace tfd::gl
