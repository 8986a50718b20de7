#pragma once
// Stochastic evolutive TF design (thesis 4.3.4, after He et al. 1996, with the lookup-table
// entries themselves as the genes). Parents survive; children come from crossover and/or the
// mutations M1 (triangular), M2 (random), M3 (rectangular) over a random region and M4 (a random
// global opacity scale). Centres, ranges, colours and opacities are drawn within settable limits.
// All randomness comes from the generator passed in, so a seed reproduces a gallery.

#include "tfd/TransferFunction1D.h"

#include <QJsonObject>

#include <random>
#include <vector>

namespace tfd::genetic {

// Region of table entries [first, last], inclusive.
struct Region {
    int first = 0, last = 0;
};

// Middle [cut1, cut2) from `middle`, the outer parts from `outer`. Both parents share a table size.
std::vector<Rgba> crossover(const std::vector<Rgba>& middle, const std::vector<Rgba>& outer, int cut1, int cut2);
// M1: opacity linear from the region's end values to `centreOpacity` at its centre.
void mutateTriangular(std::vector<Rgba>& genes, Region region, float centreOpacity);
// M2: random opacities in [lo, hi] over the region.
void mutateRandom(std::vector<Rgba>& genes, Region region, float lo, float hi, std::mt19937_64& rng);
// M3: a constant opacity over the region.
void mutateRectangular(std::vector<Rgba>& genes, Region region, float opacity);
// M4: every opacity times `factor`, clamped to [0, 1].
void mutateScale(std::vector<Rgba>& genes, float factor);
// Blends a colour into the region (full at the centre, fading to the ends).
void mutateColour(std::vector<Rgba>& genes, Region region, const Rgba& colour);

struct EvolutionParameters {
    double crossoverProbability = 0.6;
    double mutationProbability = 0.8;
    int maxMutations = 2;                       // applied one after another
    double minRegion = 0.03, maxRegion = 0.25;  // region width, fraction of the table
    float maxOpacity = 0.9f;
    float minScale = 0.6f, maxScale = 1.5f;  // M4
    double colourProbability = 0.3;          // chance a mutation also paints a random colour
};

// The next population of `size`: the parents first, unchanged, then children.
std::vector<TransferFunction1D> evolve(const std::vector<TransferFunction1D>& parents, int size, const EvolutionParameters& params,
                                       std::mt19937_64& rng);

// The operators on 2D TFs, whose genes are their widgets' parameters (through the kind's documented
// JSON, docs/TF2D.md, so the gallery needs no link to the 2D designer): crossover gives a child
// each widget of one parent or the other; mutations move a widget by up to a third of its size,
// scale its size by up to a factor 1.6 either way, its opacity by up to 1.5, turn a Gaussian by up
// to 40 degrees and shift a colour's hue. The next population of `size`: the parents first,
// unchanged, then children.
struct WidgetEvolutionParameters {
    double crossoverProbability = 0.5;
    double moveProbability = 0.7, sizeProbability = 0.5, opacityProbability = 0.5, colourProbability = 0.3, turnProbability = 0.4;
};
std::vector<QJsonObject> evolveWidgets(const std::vector<QJsonObject>& parents, int size, std::mt19937_64& rng,
                                       const WidgetEvolutionParameters& params = {});

}  // namespace tfd::genetic
