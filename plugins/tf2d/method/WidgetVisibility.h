#pragma once
// "Make visible" on a 2D widget (issue 26; Correa and Ma, TVCG 17(2), 2011, over the 2D TF's
// plane): the widgets are the materials a 2D TF shows, and a widget's share of the visibility is
// what the view shows of it. The search is the 1D one's (plugins/visibility VisibilityDesign):
// each widget's opacity is only scaled, so every widget keeps its place, shape and colour; the
// widgets that take visibility from the target are lowered (to a hundredth at most), the target
// raised where that helps. A 2D TF is where this pays: on ch2, value x occlusion tells the scalp
// from the brain, which share their values, so lowering the scalp's widget shows the brain.

#include "TransferFunction2D.h"

#include "tfd/JobRunner.h"
#include "tfd/Visibility.h"

#include <optional>
#include <vector>

namespace tfd::tf2d {

// Each widget's share of a 2D visibility histogram binned over the TF's attribute ranges `x` and
// `y` (the TF's units, as rangeOf gives them). A bin's visibility goes to the widgets in
// proportion to their opacity at its centre; the separable part, when the TF has one, is the last
// entry. Shares of the histogram's total (they sum to less than 1 where bins hold visibility no
// widget's centre opacity explains, the edges of a bilinear lookup).
std::vector<double> widgetShares(const TransferFunction2D& tf, const VisibilityHistogram& histogram, ValueRange x, ValueRange y);

// The TF with widget k's peak opacity times factors[k] (the separable part's opacity, last, when
// present), clamped to [0, 1].
TransferFunction2D scaledWidgets(const TransferFunction2D& tf, const std::vector<double>& factors);

struct WidgetVisibilityDesign {
    TransferFunction2D tf;
    int target = 0;
    double before = 0.0, after = 0.0;               // the target's share
    std::vector<double> sharesBefore, sharesAfter;  // every widget's (widgetShares)
    int evaluations = 0;
};

// Raises widget `target`'s share of the visibility. Null, with `error`, when there is no such
// widget or nothing is visible. Cancellable: throws JobCancelled.
std::optional<WidgetVisibilityDesign> makeWidgetVisible(const TransferFunction2D& tf, int target, ValueRange x, ValueRange y,
                                                        const VisibilityEvaluator& evaluate, const JobControl* control, QString* error);

}  // namespace tfd::tf2d
