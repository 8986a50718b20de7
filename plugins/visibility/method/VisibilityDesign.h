#pragma once
// Visibility-driven opacity (Correa and Ma, TVCG 17(2), 2011): searches over a 1D TF's opacity that
// read each candidate's visibility histogram (Visibility.h) through an evaluator.
//
// The TF keeps its shape: its opaque runs (the materials it shows) are only scaled, each by its own
// factor, so every peak, ramp and colour stays where the user put it. "Make visible" lowers the
// runs that take visibility from a target range and raises the target's opacity where that helps;
// "Balance" scales every run towards an equal share. Both are greedy searches over the factors,
// each step one batch of candidate TFs measured by the evaluator (the CPU reference at a low
// resolution, on the job runner in the app).

#include "tfd/JobRunner.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/Visibility.h"

#include <optional>
#include <vector>

namespace tfd::visibility {

// The SDK's (Visibility.h): opaqueRanges, sharesOf, mostVisible, VisibleRange.
using tfd::mostVisible;
using tfd::opaqueRanges;
using tfd::sharesOf;
using tfd::VisibleRange;

struct VisibilityDesign {
    TransferFunction1D tf;
    // Make visible: the target's share before and after. Balance: the distance from an even spread
    // (half the summed gap between each run's share and 1 / runs) before and after.
    double before = 0.0, after = 0.0;
    std::vector<VisibleRange> rangesBefore, rangesAfter;  // the TF's runs and their shares
    int evaluations = 0;
};

// Raises the visibility share of `target` (data units). Null, with `error`, when the evaluator
// measures nothing (the TF cannot be drawn, or nothing is visible). Cancellable: throws JobCancelled.
std::optional<VisibilityDesign> makeVisible(const TransferFunction1D& tf, ValueRange target, const VisibilityEvaluator& evaluate,
                                            const JobControl* control, QString* error);
// Spreads the visibility evenly over the TF's opaque runs (at least two).
std::optional<VisibilityDesign> balance(const TransferFunction1D& tf, const VisibilityEvaluator& evaluate, const JobControl* control, QString* error);

// The TF with each point's opacity scaled by the factor of the range that holds it (points in no
// range unchanged), clamped to [0, 1]. The ranges' ends get points of their own first, so a ramp
// that crosses an end is scaled on each side only. (Public for the tests.)
TransferFunction1D scaledOpacity(const TransferFunction1D& tf, const std::vector<ValueRange>& ranges, const std::vector<double>& factors);

}  // namespace tfd::visibility
