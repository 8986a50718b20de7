#pragma once
/// @file
/// Visibility histograms (Correa and Ma, "Visibility histograms and visibility-driven transfer
/// functions", IEEE TVCG 17(2), 2011). The visibility of a sample along a ray is its opacity times
/// the transparency in front of it, (1 - A) * alpha: exactly what the sample adds to its pixel's
/// accumulated opacity A. Summed over the pixels of a view and binned by the quantity the TF
/// reads, it says what the image is made of; its total is the image's summed pixel opacity.
///
/// The renderers fill these (the CPU reference and the GL ray caster); designers read them through
/// the interaction state (the main view's, after each full frame) or a VisibilityEvaluator (any TF,
/// synchronously, for searches running as jobs).

#include "tfd/ViewState.h"
#include "tfd/Volume.h"
#include "tfd/tfcore_export.h"

#include <QJsonObject>
#include <QSize>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace tfd {

class JobControl;
class TransferFunction;
class TransferFunction1D;

struct TFCORE_EXPORT VisibilityHistogram {
    /// The binned quantities, in their units: x (the value a 1D table reads, or a 2D table's first
    /// axis), and y for a 2D table. Bins of equal width over each range; values beyond a range
    /// count in its end bins, as the tables clamp them.
    QString xLabel, yLabel;
    ValueRange x{0.0, 1.0}, y{0.0, 1.0};
    int width = 0, height = 1;
    /// width * height bins, row-major (row j: y bin j), in pixel-opacity units.
    std::vector<double> bins;
    /// Sum over the pixels of each pixel's accumulated opacity (what the bins add up to).
    double accumulatedAlpha = 0.0;
    QSize pixels;  ///< the image the rays were cast for

    static VisibilityHistogram binned(const QString& xLabel, ValueRange x, int width, const QString& yLabel = {}, ValueRange y = {}, int height = 1);
    bool isEmpty() const { return bins.empty(); }
    bool isTwoDimensional() const { return height > 1; }
    double total() const;
    /// Per x bin, summed over y.
    std::vector<double> profile() const;
    /// The bin of a value of x (clamped), and the values a bin spans.
    int xBin(double value) const;
    ValueRange xBinRange(int bin) const;
    int yBin(double value) const;
    /// The fraction of the total visibility whose x lies in `range` (bins that straddle an end
    /// counted in proportion to their overlap). 0 when nothing is visible.
    double shareOf(ValueRange range) const;
    /// The fraction of the total in the x-y rectangle (2D; equals shareOf for 1D).
    double shareOf(ValueRange xRange, ValueRange yRange) const;
    /// Adds another histogram of the same binning (a worker's partial sums).
    void add(const VisibilityHistogram& other);

    /// {"x": {"label", "min", "max", "bins"}, "y": {...} (2D), "pixels": [w, h],
    ///  "accumulatedAlpha", "total", "visibility": [...]} in data units.
    QJsonObject toJson() const;
};

/// A run of a 1D TF's value axis where it has opacity (a material it shows), with its share of a
/// visibility histogram: what "Make visible" weighs, "Balance" evens and the gallery names.
struct VisibleRange {
    ValueRange range;
    double share = 0.0;
};
/// The TF's opaque runs (opacity above 1e-3 over its table), in data units, in order.
TFCORE_EXPORT std::vector<ValueRange> opaqueRanges(const TransferFunction1D& tf);
/// Each range's share of a histogram's visibility.
TFCORE_EXPORT std::vector<VisibleRange> sharesOf(const VisibilityHistogram& histogram, const std::vector<ValueRange>& ranges);
/// The range with the largest share; nullopt when nothing is visible.
TFCORE_EXPORT std::optional<VisibleRange> mostVisible(const std::vector<VisibleRange>& ranges);

/// How visibility is measured when a designer asks: the image size of the rays (a stated fraction
/// of the view's), and the camera (the main view's when not given).
struct VisibilityOptions {
    QSize size{128, 128};
    std::optional<Camera> camera;
};

/// The visibility histogram of a TF over the document's volume, seen as the options say (the rest
/// of the view, its cut and lighting, as the main view has it when the evaluator was made). Safe to
/// call from any thread and many at once: searches over TFs run it on the job runner. An empty
/// histogram when the TF cannot be drawn.
using VisibilityEvaluator = std::function<VisibilityHistogram(const TransferFunction& tf, const JobControl* control)>;

}  // namespace tfd
