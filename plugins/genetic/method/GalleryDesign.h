#pragma once
// A gallery of different looks (level 1 of the thesis's interface, section 4.3.2), on real scans.
//
// Boundary emphasis alone, with random subsets of boundary values, shows the same outer surface
// again and again in other hues. Here generation aims at coverage: every boundary found is
// emphasised alone, then pairs and triples of boundaries, with opacities and widths varied within
// what keeps the emphasised structure visible. Candidates are rendered small with one neutral
// colour (structure only, never colour, decides what looks different), grouped by image
// similarity, and one tile per group fills the gallery; a tile carries the count of the
// near-duplicates folded into it.
//
// "The same look": each thumbnail's luminance averaged over a 21 x 21 grid of blocks (6 x 6 pixels
// at 128 x 128), normalised to zero mean and unit variance over the blocks where either image shows
// the volume; two thumbnails look the same when these correlate at kSameLook (0.8) or more. It is
// blind to hue and to overall brightness, and sees where structures are and how they are shaded.

#include "BoundaryEmphasis.h"
#include "tfd/Visibility.h"

#include <QImage>

#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <vector>

namespace tfd::genetic {

// The gallery is built on boundary emphasis (the plugin declares the dependency): its analysis,
// emphases and TF generation, by their own names.
using boundary::Boundary;
using boundary::BoundaryAnalysis;
using boundary::BoundaryColours;
using boundary::BoundaryParameters;
using boundary::boundaryTf;
using boundary::Emphasis;
using boundary::emphasisTf;
using boundary::generateBoundaryTf;
using boundary::Material;
using boundary::paletteName;
using boundary::palettes;
using boundary::TfGenerationParameters;
using boundary::tissueColour;

inline constexpr int kLookGrid = 21;              // blocks per side
inline constexpr double kSameLook = 0.8;          // correlation at or above which two looks are one
inline constexpr double kNearlyIdentical = 0.97;  // for "More like this": only copies collapse
inline constexpr double kMaxSpeckle = 0.10;       // of the visible pixels with at most one visible neighbour
inline constexpr double kMinVisible = 0.02;       // of the tile

struct LookSignature {
    std::vector<float> luminance;       // per block, 0..1
    std::vector<std::uint8_t> visible;  // per block: a quarter of its pixels show the volume
    double visibleFraction = 0.0;       // of the tile's pixels
    double speckleFraction = 0.0;       // of the visible pixels, with at most one visible neighbour

    // A pixel shows the volume when it differs from the background by more than 10 of 255 in a
    // channel.
    static LookSignature of(const QImage& thumbnail, QRgb background);
    bool speckled() const { return visibleFraction > 0 && speckleFraction >= kMaxSpeckle; }
    bool nearlyEmpty() const { return visibleFraction < kMinVisible; }
};

// Correlation of the normalised block luminances over the blocks either shows; 1 for two empty
// images, 0 when one is flat.
double lookCorrelation(const LookSignature& a, const LookSignature& b);
// Distinct looks by the greedy rule: in order, an image is a new look unless it looks the same as
// an earlier new look.
int distinctLooks(const std::vector<LookSignature>& looks, double threshold = kSameLook);

// A candidate TF and what it emphasises (empty for a child of the genetic operators).
//
// A buried design (issue 26, the occlusion spectrum) draws its TF only where a voxel is buried:
// as the separable part of a 2D TF over value x occlusion, its opacity times a ramp over the
// voxel's occlusion from 0 at `buriedFrom` to 1 at kBuriedRamp times it. The occlusion is the
// mean normalised value within 4 voxels (core/sdk Occlusion.h), so a voxel deep in its own
// material has about its own normalised value, one within reach of air about half of it: the
// ramp at that value keeps the inside of a structure and drops where it faces air. On ch2 the
// scalp's fat and the white matter share values; no 1D TF shows the brain without the scalp,
// a buried one does. The 2D kind is the tf2d plugin's, built from its documented JSON through
// the SDK's kind registry; without that plugin there are no buried designs.
inline constexpr float kBuriedRamp = 1.1f;
inline constexpr int kBuriedRadius = 12;  // voxels: wider than ch2's scalp (measured: see GalleryDesign.cpp)
// Where a revealing round's buried design starts to show, times its target's own normalised value.
inline constexpr double kBuriedLevel = 0.8;
// A buried design whose preview looks this like its source's (correlation), or still shows this
// much of the pixels its source shows, reveals nothing new.
inline constexpr double kSameVariant = 0.9;
inline constexpr double kVariantKeeps = 0.9;
struct Design {
    TransferFunction1D tf;
    std::vector<Emphasis> emphasis;
    float buriedFrom = 0.f;  // occlusion from which it shows; 0: everywhere (the 1D TF itself)

    bool buried() const { return buriedFrom > 0.f; }
    // The boundary emphasised alone, or -1.
    int singleBoundary() const;
    // "2+3", "1+m2" (boundaries from 1, materials as m1, m2, ...), "-" for none; " inside" after
    // a buried design's.
    QString label() const;
    // What is drawn, opened and saved: the 1D TF, or the buried 2D TF (null when the 2D kind is
    // not registered).
    std::shared_ptr<const TransferFunction> drawn() const;
    // The same with one neutral colour (structureOnly): what candidates are grouped by.
    std::shared_ptr<const TransferFunction> structure() const;
};
// `tf` shown only where the occlusion reaches `from` (see Design); null without the 2D kind.
std::unique_ptr<TransferFunction> buriedTf(const TransferFunction1D& tf, float from);
// Whether buried designs can be made (the 2D kind is registered).
bool buriedDesignsAvailable();

// The opacity band `level` (0 strong, 1 medium, 2 faint) of the parameters' range, on a log scale
// from a tenth of the minimum to the maximum. A faint outer surface lets the inner ones show
// through (a steep rim is crossed in a voxel, a soft inner boundary over several): another look.
std::pair<float, float> opacityLevel(const TfGenerationParameters& params, int level);

// What a generated TF may emphasise: every boundary (whole, or its lower or upper half) and every
// material that is neither background nor an end of the range.
std::vector<Emphasis> emphasisTargets(const BoundaryAnalysis& analysis);
// Every target alone in each opacity level: whole boundaries first, then the others.
std::vector<Design> singleDesigns(const BoundaryAnalysis& analysis, const TfGenerationParameters& params, std::mt19937_64& rng);
// Up to `count` pairs and triples of targets (at least one boundary among them), each with a level
// `allowed` accepts (all when empty).
std::vector<Design> combinationDesigns(const BoundaryAnalysis& analysis, int count, const TfGenerationParameters& params, std::mt19937_64& rng,
                                       const std::function<bool(const Emphasis&, int level)>& allowed);
// `count` designs for coverage: the singles, then combinations.
std::vector<Design> coverageDesigns(const BoundaryAnalysis& analysis, int count, const TfGenerationParameters& params, std::mt19937_64& rng);
// Variations of one design ("More like this"): its boundaries with other opacities, widths,
// positions and colours, then with one boundary added or left out, then small mutations.
std::vector<Design> variationsOf(const Design& design, const BoundaryAnalysis& analysis, int count, const TfGenerationParameters& params,
                                 std::mt19937_64& rng);
// The TF with one neutral colour and its opacities: what the candidates are grouped by.
TransferFunction1D structureOnly(const TransferFunction1D& tf);

// A tile of the gallery: the design shown and the near-duplicates folded into it.
struct Tile {
    int design = -1;           // index into the candidates
    std::vector<int> members;  // every candidate of its group, design first
};

// What a candidate makes visible (issue 26): its TF's opaque runs with their shares of the
// visibility of its preview (same view, kPreviewSize rays), the most visible first named by the
// caption, the least visible the one "Reveal" brings forward.
struct Revealed {
    std::vector<VisibleRange> ranges;
    std::optional<VisibleRange> most() const { return mostVisible(ranges); }
    std::optional<VisibleRange> least() const;  // of the ranges with opacity; with one range, it
};
Revealed revealedBy(const TransferFunction1D& tf, const VisibilityHistogram& visibility);
// Two candidates show the same target when their most visible ranges overlap by half the narrower
// one; without visibility for either, they do (the look alone decides).
bool sameTarget(const Revealed* a, const Revealed* b);

struct SelectionRules {
    int count = 36;
    double threshold = kSameLook;
    int reserved = 0;  // the first candidates (parents) are tiles whatever they look like
};

// Groups candidates by look: the reserved ones first, then one single view of every boundary (the
// clean one if there is one: neither speckled nor nearly empty), then one group per further look
// in candidate order. Speckled or nearly empty candidates are rejected unless they are the one
// view of their boundary. Every group is returned (the gallery shows the first `count`, the rest
// are spares); every candidate is in exactly one group's members or in `rejected`.
struct Selection {
    std::vector<Tile> tiles;
    std::vector<int> rejected;
};
// With `revealed` (one per candidate, or empty), candidates that look the same but make different
// targets most visible are different tiles: grouped by what they show, not only by how it looks.
// With `variantOf` (one per candidate, or empty; -1 for none), candidate i is a buried design made
// from candidate variantOf[i]: if it looks like its source (kSameVariant) it joins the source's
// group; otherwise it shows the inside, a target of its own: it is grouped only with other buried
// designs, and its groups come right after the boundaries' single views.
Selection selectTiles(const std::vector<Design>& candidates, const std::vector<LookSignature>& looks, int boundaryCount, const SelectionRules& rules,
                      const std::vector<Revealed>& revealed = {}, const std::vector<int>& variantOf = {});

// The opacity a revealing candidate keeps of the range that hid the others (GalleryAssembly).
inline constexpr float kRevealFactor = 0.12f;

// Candidates per tile, and the size their structure-only previews are drawn at: six times the
// tiles at a quarter of the pixels cost one and a half sets of full thumbnails.
inline constexpr int kCandidatesPerTile = 6;
inline constexpr int kPreviewSize = 64;

// Builds a gallery step by step, for a synchronous renderer (buildGallery) and for the app's
// asynchronous thumbnail service alike:
//   1. previewRequests(): every candidate with one neutral colour, to draw at kPreviewSize;
//      setPreviews() groups them (selectTiles);
//   2. pendingTiles(): the shown tiles still without a thumbnail, to draw in colour at full size;
//      setThumbnail() for each;
//   3. settle(): tiles whose thumbnails look the same after all (previews are small) merge into
//      the earlier one, spare groups take their places; true when those need thumbnails (back to 2).
// Merging can only remove looks, so what the user sees is at least as diverse as the previews,
// and colour never adds diversity.
class GalleryAssembly {
public:
    // Over given candidates (Evolve's children, "More like this"): one round of previews.
    GalleryAssembly(std::vector<Design> candidates, int boundaryCount, const SelectionRules& rules, QRgb background);
    // A fresh gallery over an analysis, in two rounds of previews: every target alone first, then
    // pairs and triples that leave out the (target, level) pairs whose single view only repeats
    // the dominant look (an opaque outer surface hides whatever it is combined with).
    static GalleryAssembly fresh(std::shared_ptr<const BoundaryAnalysis> analysis, const TfGenerationParameters& params, const SelectionRules& rules,
                                 std::mt19937_64 rng, QRgb background);

    // Buried designs in the revealing round (see Design) over the volume's field (the occlusion's
    // occupancy is its value normalised over its range); off unless asked for, and where the
    // grid is shorter than 4 radii along an axis (the 5 mm CT's 28 slices).
    void allowBuried(const Volume& volume, int field);

    // The candidates still to preview (none once every round is in), structure only.
    std::vector<std::shared_ptr<const TransferFunction>> previewRequests() const;
    // The previews' images, and their visibility histograms (one per image, or none: look only).
    void setPreviews(const std::vector<QImage>& images, const std::vector<VisibilityHistogram>& visibility = {});
    std::vector<int> pendingTiles() const;
    void setThumbnail(int tile, const QImage& image);
    bool settle();

    const std::vector<Design>& candidates() const { return m_candidates; }
    const std::vector<LookSignature>& previews() const { return m_previews; }
    const std::vector<Tile>& tiles() const { return m_shown; }
    const std::vector<QImage>& thumbnails() const { return m_thumbnails; }
    const Design& design(int tile) const { return m_candidates[std::size_t(m_shown[std::size_t(tile)].design)]; }
    // What a shown tile makes visible (null without visibility).
    const Revealed* revealed(int tile) const;

private:
    void select();
    void addBuried(std::vector<Design>& out);

    std::shared_ptr<const BoundaryAnalysis> m_analysis;  // for a fresh gallery's second round
    TfGenerationParameters m_params;
    std::mt19937_64 m_rng;
    std::vector<Design> m_candidates;
    int m_boundaryCount;
    SelectionRules m_rules;
    QRgb m_background;
    std::vector<LookSignature> m_previews;
    std::vector<Revealed> m_revealed;  // per candidate, when the previews came with visibility
    std::vector<Tile> m_shown, m_spare;
    std::vector<QImage> m_thumbnails;
    std::vector<bool> m_protected;  // reserved tiles and boundaries' single views never merge away
    int m_rounds = 0;
    bool m_revealRound = false;  // the candidates that reveal what others hide are in
    std::optional<ValueRange> m_buriedRange;
    std::vector<int> m_variantOf;  // per candidate: the one a buried design was made from, or -1
};

// Draws TFs at a size; with `visibility` (not null), measures each one's visibility histogram over
// the same rays into it, one per TF.
using ThumbnailRenderer = std::function<std::vector<QImage>(const std::vector<std::shared_ptr<const TransferFunction>>&, QSize,
                                                            std::vector<VisibilityHistogram>* visibility)>;
// Runs an assembly to the end with a synchronous renderer (the CLI, tests); with `measure`, the
// previews' visibility is measured with them and groups the candidates.
GalleryAssembly buildGallery(GalleryAssembly assembly, QSize size, const ThumbnailRenderer& render, bool measure = true);

}  // namespace tfd::genetic
