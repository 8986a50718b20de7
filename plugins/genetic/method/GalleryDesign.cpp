#include "GalleryDesign.h"

#include "Genetic.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tfd::genetic {

LookSignature LookSignature::of(const QImage& thumbnail, QRgb background) {
    LookSignature s;
    const QImage img = thumbnail.convertToFormat(QImage::Format_RGB32);
    const int w = img.width(), h = img.height();
    s.luminance.assign(std::size_t(kLookGrid * kLookGrid), 0.f);
    s.visible.assign(std::size_t(kLookGrid * kLookGrid), 0);
    if (w < kLookGrid || h < kLookGrid) return s;
    std::vector<std::uint8_t> shows(std::size_t(w) * std::size_t(h));
    const int br = qRed(background), bg = qGreen(background), bb = qBlue(background);
    for (int y = 0; y < h; ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < w; ++x) {
            const QRgb c = line[x];
            const int diff = std::max({std::abs(qRed(c) - br), std::abs(qGreen(c) - bg), std::abs(qBlue(c) - bb)});
            shows[std::size_t(y) * std::size_t(w) + std::size_t(x)] = diff > 10;
        }
    }
    std::size_t visible = 0, lonely = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!shows[std::size_t(y) * std::size_t(w) + std::size_t(x)]) continue;
            ++visible;
            int neighbours = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if ((dx || dy) && nx >= 0 && ny >= 0 && nx < w && ny < h) neighbours += shows[std::size_t(ny) * std::size_t(w) + std::size_t(nx)];
                }
            lonely += neighbours <= 1;
        }
    s.visibleFraction = double(visible) / (double(w) * h);
    s.speckleFraction = visible ? double(lonely) / double(visible) : 0.0;
    for (int by = 0; by < kLookGrid; ++by)
        for (int bx = 0; bx < kLookGrid; ++bx) {
            const int x0 = bx * w / kLookGrid, x1 = (bx + 1) * w / kLookGrid, y0 = by * h / kLookGrid, y1 = (by + 1) * h / kLookGrid;
            double sum = 0;
            int shown = 0, n = 0;
            for (int y = y0; y < y1; ++y) {
                const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
                for (int x = x0; x < x1; ++x, ++n) {
                    const QRgb c = line[x];
                    sum += 0.299 * qRed(c) + 0.587 * qGreen(c) + 0.114 * qBlue(c);
                    shown += shows[std::size_t(y) * std::size_t(w) + std::size_t(x)];
                }
            }
            const auto b = std::size_t(by * kLookGrid + bx);
            s.luminance[b] = n ? float(sum / (255.0 * n)) : 0.f;
            s.visible[b] = n && 4 * shown >= n;
        }
    return s;
}

double lookCorrelation(const LookSignature& a, const LookSignature& b) {
    std::vector<std::size_t> blocks;
    for (std::size_t i = 0; i < a.visible.size() && i < b.visible.size(); ++i)
        if (a.visible[i] || b.visible[i]) blocks.push_back(i);
    if (blocks.empty()) return 1.0;  // both empty
    auto moments = [&](const std::vector<float>& l, double& mean, double& sd) {
        mean = 0;
        for (auto i : blocks) mean += l[i];
        mean /= double(blocks.size());
        double var = 0;
        for (auto i : blocks) var += (l[i] - mean) * (l[i] - mean);
        sd = std::sqrt(var / double(blocks.size()));
    };
    double ma, sa, mb, sb;
    moments(a.luminance, ma, sa);
    moments(b.luminance, mb, sb);
    if (sa < 1e-6 || sb < 1e-6) return sa < 1e-6 && sb < 1e-6 ? 1.0 : 0.0;
    double c = 0;
    for (auto i : blocks) c += (a.luminance[i] - ma) * (b.luminance[i] - mb);
    return c / (double(blocks.size()) * sa * sb);
}

int distinctLooks(const std::vector<LookSignature>& looks, double threshold) {
    std::vector<const LookSignature*> leaders;
    for (const auto& l : looks)
        if (std::none_of(leaders.begin(), leaders.end(), [&](const LookSignature* k) { return lookCorrelation(*k, l) >= threshold; }))
            leaders.push_back(&l);
    return int(leaders.size());
}

int Design::singleBoundary() const {
    return emphasis.size() == 1 && emphasis.front().kind == Emphasis::Kind::Boundary && emphasis.front().part == Emphasis::Part::Whole
               ? emphasis.front().index
               : -1;
}

QString Design::label() const {
    QStringList parts;
    for (const Emphasis& e : emphasis) {
        if (e.kind == Emphasis::Kind::Material)
            parts << QStringLiteral("m%1").arg(e.index + 1);
        else
            parts << QString::number(e.index + 1) + (e.part == Emphasis::Part::Lower   ? QStringLiteral("a")
                                                     : e.part == Emphasis::Part::Upper ? QStringLiteral("b")
                                                                                       : QString());
    }
    const QString name = parts.isEmpty() ? QStringLiteral("-") : parts.join(QLatin1Char('+'));
    return buried() ? name + QStringLiteral(" inside") : name;
}

namespace {
const QString kBuriedKind = QStringLiteral("tf2d");
}

std::unique_ptr<TransferFunction> buriedTf(const TransferFunction1D& tf, float from) {
    if (!buriedDesignsAvailable()) return nullptr;
    // The tf2d plugin's interchange form (docs/TF2D.md): no widgets, the 1D TF as the separable
    // part, its opacity times the ramp over the occlusion axis.
    const QJsonObject json{
        {"kind", kBuriedKind},
        {"attributes", QJsonArray{QStringLiteral("value"), QStringLiteral("occlusion:%1").arg(kBuriedRadius)}},
        {"field", tf.field()},
        {"widgets", QJsonArray{}},
        {"separable",
         QJsonObject{{"value", tf.toJson()},
                     {"secondOpacity", QJsonArray{QJsonArray{double(from), 0.0}, QJsonArray{double(std::min(1.f, from * kBuriedRamp)), 1.0}}}}}};
    QString error;
    auto made = TransferFunction::fromJson(json, &error);
    if (!made) qWarning("Buried gallery design: %s", qPrintable(error));
    return made;
}

bool buriedDesignsAvailable() { return TransferFunction::isKindRegistered(kBuriedKind); }

std::shared_ptr<const TransferFunction> Design::drawn() const {
    if (!buried()) return std::make_shared<TransferFunction1D>(tf);
    return buriedTf(tf, buriedFrom);
}

std::shared_ptr<const TransferFunction> Design::structure() const {
    const TransferFunction1D grey = structureOnly(tf);
    if (!buried()) return std::make_shared<TransferFunction1D>(grey);
    return buriedTf(grey, buriedFrom);
}

std::pair<float, float> opacityLevel(const TfGenerationParameters& p, int level) {
    const double lo = std::log(std::max(1e-3f, p.minOpacity) / 10.0), hi = std::log(std::max(p.minOpacity, p.maxOpacity));
    level = std::clamp(level, 0, 2);
    return {float(std::exp(lo + (hi - lo) * (2 - level) / 3.0)), float(std::exp(lo + (hi - lo) * (3 - level) / 3.0))};
}

namespace {

Emphasis at(Emphasis::Kind kind, int index, const TfGenerationParameters& p, int level, Emphasis::Part part = Emphasis::Part::Whole) {
    const auto [lo, hi] = opacityLevel(p, level);
    Emphasis e{kind, index, lo, hi};
    e.part = part;
    return e;
}

}  // namespace

std::vector<Emphasis> emphasisTargets(const BoundaryAnalysis& a) {
    std::vector<Emphasis> targets;
    for (int b = 0; b < int(a.boundaries.size()); ++b)
        for (auto part : {Emphasis::Part::Whole, Emphasis::Part::Lower, Emphasis::Part::Upper}) {
            Emphasis e{Emphasis::Kind::Boundary, b};
            e.part = part;
            targets.push_back(e);
        }
    for (int m = 0; m < int(a.materials.size()); ++m)
        if (!a.isBackground(m) && !a.materials[std::size_t(m)].implicit) targets.push_back({Emphasis::Kind::Material, m});
    return targets;
}

std::vector<Design> singleDesigns(const BoundaryAnalysis& a, const TfGenerationParameters& params, std::mt19937_64& rng) {
    std::vector<Design> designs;
    const auto targets = emphasisTargets(a);
    auto add = [&](const Emphasis& t, int level) {
        std::vector<Emphasis> e{at(t.kind, t.index, params, level, t.part)};
        designs.push_back({emphasisTf(a, e, params, rng), std::move(e)});
    };
    // Whole boundaries first (the coverage every gallery owes), then the other targets.
    for (int level : {0, 1, 2})
        for (const Emphasis& t : targets)
            if (t.kind == Emphasis::Kind::Boundary && t.part == Emphasis::Part::Whole) add(t, level);
    for (int level : {0, 1, 2})
        for (const Emphasis& t : targets)
            if (t.kind == Emphasis::Kind::Material || t.part != Emphasis::Part::Whole) add(t, level);
    return designs;
}

std::vector<Design> combinationDesigns(const BoundaryAnalysis& a, int count, const TfGenerationParameters& params, std::mt19937_64& rng,
                                       const std::function<bool(const Emphasis&, int level)>& allowed) {
    std::vector<Design> designs;
    const auto targets = emphasisTargets(a);
    // The (target, level) pairs that may be combined.
    std::vector<std::vector<int>> levels(targets.size());
    for (std::size_t t = 0; t < targets.size(); ++t)
        for (int level : {0, 1, 2})
            if (!allowed || allowed(targets[t], level)) levels[t].push_back(level);
    std::vector<std::size_t> usable;
    for (std::size_t t = 0; t < targets.size(); ++t)
        if (!levels[t].empty()) usable.push_back(t);
    if (usable.size() < 2) return designs;
    auto isBoundary = [&](std::size_t t) { return targets[t].kind == Emphasis::Kind::Boundary; };
    auto sameStructure = [&](std::size_t x, std::size_t y) { return targets[x].kind == targets[y].kind && targets[x].index == targets[y].index; };
    auto add = [&](const std::vector<std::pair<std::size_t, int>>& picks) {
        std::vector<Emphasis> e;
        for (auto [t, level] : picks) e.push_back(at(targets[t].kind, targets[t].index, params, level, targets[t].part));
        designs.push_back({emphasisTf(a, e, params, rng), std::move(e)});
    };
    // Pairs first, every allowed one in a random order (up to two thirds of the count), so no
    // pair of structures is left to chance; then random triples.
    std::vector<std::vector<std::pair<std::size_t, int>>> pairs;
    for (std::size_t i = 0; i < usable.size(); ++i)
        for (std::size_t j = i + 1; j < usable.size(); ++j) {
            const std::size_t x = usable[i], y = usable[j];
            if (sameStructure(x, y) || (!isBoundary(x) && !isBoundary(y))) continue;
            for (int lx : levels[x])
                for (int ly : levels[y]) pairs.push_back({{x, lx}, {y, ly}});
        }
    std::shuffle(pairs.begin(), pairs.end(), rng);
    const std::size_t pairCount = std::min(pairs.size(), std::size_t(std::max(0, 2 * count / 3)));
    for (std::size_t i = 0; i < pairCount; ++i) add(pairs[i]);
    for (int round = 0; int(designs.size()) < count && round < 20 * count; ++round) {
        std::vector<std::size_t> pick = usable;
        std::shuffle(pick.begin(), pick.end(), rng);
        std::vector<std::pair<std::size_t, int>> chosen;
        for (std::size_t t : pick) {
            if (chosen.size() == 3) break;
            if (std::any_of(chosen.begin(), chosen.end(), [&](const auto& c) { return sameStructure(c.first, t); })) continue;
            const auto& ls = levels[t];
            chosen.push_back({t, ls[std::uniform_int_distribution<std::size_t>(0, ls.size() - 1)(rng)]});
        }
        if (chosen.size() < 3 && pairs.size() > pairCount) continue;
        if (chosen.size() < 2 || std::none_of(chosen.begin(), chosen.end(), [&](const auto& c) { return isBoundary(c.first); })) continue;
        add(chosen);
    }
    return designs;
}

std::vector<Design> coverageDesigns(const BoundaryAnalysis& a, int count, const TfGenerationParameters& params, std::mt19937_64& rng) {
    std::vector<Design> designs;
    if (a.boundaries.empty()) {
        for (int i = 0; i < count; ++i) designs.push_back({generateBoundaryTf(a, params, rng), {}});
        return designs;
    }
    designs = singleDesigns(a, params, rng);
    if (int(designs.size()) >= count) {
        designs.resize(std::size_t(std::max(0, count)));
        return designs;
    }
    auto more = combinationDesigns(a, count - int(designs.size()), params, rng, {});
    designs.insert(designs.end(), more.begin(), more.end());
    return designs;
}

std::vector<Design> variationsOf(const Design& design, const BoundaryAnalysis& a, int count, const TfGenerationParameters& params,
                                 std::mt19937_64& rng) {
    std::vector<Design> out;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int k = int(a.boundaries.size());
    genetic::EvolutionParameters small;
    small.crossoverProbability = 0.0;
    small.maxMutations = 1;
    small.maxRegion = 0.08;
    small.minScale = 0.8f;
    small.maxScale = 1.25f;
    for (int i = 0; i < count; ++i) {
        const double r = u(rng);
        if (!design.emphasis.empty() && r < 0.55) {
            // The same structures, with other widths, positions, opacities (within their bands) and colours.
            out.push_back({emphasisTf(a, design.emphasis, params, rng), design.emphasis});
        } else if (!design.emphasis.empty() && r < 0.8 && k > 1) {
            // One boundary more or one fewer.
            std::vector<Emphasis> e = design.emphasis;
            std::vector<int> missing;
            for (int b = 0; b < k; ++b)
                if (std::none_of(e.begin(), e.end(), [&](const Emphasis& x) { return x.kind == Emphasis::Kind::Boundary && x.index == b; }))
                    missing.push_back(b);
            if (e.size() > 1 && (missing.empty() || u(rng) < 0.5)) {
                e.erase(e.begin() + std::ptrdiff_t(std::uniform_int_distribution<std::size_t>(0, e.size() - 1)(rng)));
            } else if (!missing.empty()) {
                e.push_back(at(Emphasis::Kind::Boundary, missing[std::uniform_int_distribution<std::size_t>(0, missing.size() - 1)(rng)], params,
                               std::uniform_int_distribution<int>(0, 2)(rng)));
            }
            out.push_back({emphasisTf(a, e, params, rng), e});
        } else {
            // Its own table, mutated a little (M1 to M4 over narrow regions).
            auto child = genetic::evolve({design.tf}, 2, small, rng);
            out.push_back({child.back(), design.emphasis});
        }
    }
    for (Design& d : out) d.buriedFrom = design.buriedFrom;  // a buried design's variations stay buried
    return out;
}

TransferFunction1D structureOnly(const TransferFunction1D& tf) {
    std::vector<Rgba> table = tf.table();
    for (Rgba& e : table) e = {0.85f, 0.85f, 0.85f, e.a};
    TransferFunction1D grey(tf.range(), tf.tableSize());
    grey.setField(tf.field());
    grey.setTable(table);
    return grey;
}

std::optional<VisibleRange> Revealed::least() const {
    const auto it = std::min_element(ranges.begin(), ranges.end(), [](const VisibleRange& a, const VisibleRange& b) { return a.share < b.share; });
    if (it == ranges.end()) return std::nullopt;
    return *it;
}

Revealed revealedBy(const TransferFunction1D& tf, const VisibilityHistogram& visibility) {
    if (visibility.isEmpty()) return {};
    return {sharesOf(visibility, opaqueRanges(tf))};
}

bool sameTarget(const Revealed* a, const Revealed* b) {
    const auto ma = a ? a->most() : std::nullopt, mb = b ? b->most() : std::nullopt;
    if (!ma || !mb) return true;
    const double overlap = std::min(ma->range.max, mb->range.max) - std::max(ma->range.min, mb->range.min);
    const double narrower = std::min(ma->range.span(), mb->range.span());
    return overlap >= 0.5 * narrower;
}

Selection selectTiles(const std::vector<Design>& candidates, const std::vector<LookSignature>& looks, int boundaryCount, const SelectionRules& rules,
                      const std::vector<Revealed>& revealed, const std::vector<int>& variantOf) {
    Selection s;
    auto revealedOf = [&](int i) { return std::size_t(i) < revealed.size() ? &revealed[std::size_t(i)] : nullptr; };
    auto sourceOf = [&](int i) { return std::size_t(i) < variantOf.size() ? variantOf[std::size_t(i)] : -1; };
    const int n = int(std::min(candidates.size(), looks.size()));
    std::vector<bool> placed(std::size_t(n), false);
    auto open = [&](int i) {
        s.tiles.push_back({i, {i}});
        placed[std::size_t(i)] = true;
    };
    const auto clean = [&](int i) { return !looks[std::size_t(i)].speckled() && !looks[std::size_t(i)].nearlyEmpty(); };
    for (int i = 0; i < std::min(rules.reserved, n); ++i) open(i);
    // Every boundary alone, once: coverage comes before looking different.
    for (int b = 0; b < boundaryCount; ++b) {
        int pick = -1;
        for (int i = rules.reserved; i < n; ++i) {
            if (placed[std::size_t(i)] || candidates[std::size_t(i)].singleBoundary() != b) continue;
            if (pick < 0) pick = i;
            if (clean(i)) {
                pick = i;
                break;
            }
        }
        if (pick >= 0) open(pick);
    }
    // The buried designs: copies of their sources wait for the source's group; the others are the
    // inside's views, grouped among themselves.
    std::vector<int> copies;
    const std::size_t firstBuried = s.tiles.size();
    for (int i = rules.reserved; i < n; ++i) {
        const int source = sourceOf(i);
        if (placed[std::size_t(i)] || source < 0 || source >= n) continue;
        placed[std::size_t(i)] = true;
        const LookSignature &mine = looks[std::size_t(i)], &its = looks[std::size_t(source)];
        if (lookCorrelation(mine, its) >= kSameVariant || mine.visibleFraction >= kVariantKeeps * its.visibleFraction) {
            copies.push_back(i);
            continue;
        }
        if (!clean(i)) {
            s.rejected.push_back(i);
            continue;
        }
        auto same = std::find_if(s.tiles.begin() + std::ptrdiff_t(firstBuried), s.tiles.end(), [&](const Tile& t) {
            return lookCorrelation(looks[std::size_t(t.design)], looks[std::size_t(i)]) >= rules.threshold &&
                   sameTarget(revealedOf(t.design), revealedOf(i));
        });
        if (same != s.tiles.end())
            same->members.push_back(i);
        else
            open(i);
    }
    const std::size_t lastBuried = s.tiles.size();
    for (int i = rules.reserved; i < n; ++i) {
        if (placed[std::size_t(i)]) continue;
        placed[std::size_t(i)] = true;
        if (!clean(i)) {
            s.rejected.push_back(i);
            continue;
        }
        auto same = std::find_if(s.tiles.begin(), s.tiles.end(), [&](const Tile& t) {
            const auto k = std::size_t(&t - s.tiles.data());
            return (k < firstBuried || k >= lastBuried) && lookCorrelation(looks[std::size_t(t.design)], looks[std::size_t(i)]) >= rules.threshold &&
                   sameTarget(revealedOf(t.design), revealedOf(i));
        });
        if (same != s.tiles.end())
            same->members.push_back(i);
        else
            open(i);
    }
    for (int i : copies) {
        const int source = sourceOf(i);
        auto home = std::find_if(s.tiles.begin(), s.tiles.end(),
                                 [&](const Tile& t) { return std::find(t.members.begin(), t.members.end(), source) != t.members.end(); });
        if (home != s.tiles.end())
            home->members.push_back(i);
        else
            s.rejected.push_back(i);
    }
    return s;
}

GalleryAssembly::GalleryAssembly(std::vector<Design> candidates, int boundaryCount, const SelectionRules& rules, QRgb background)
    : m_candidates(std::move(candidates)), m_boundaryCount(boundaryCount), m_rules(rules), m_background(background) {}

GalleryAssembly GalleryAssembly::fresh(std::shared_ptr<const BoundaryAnalysis> analysis, const TfGenerationParameters& params,
                                       const SelectionRules& rules, std::mt19937_64 rng, QRgb background) {
    std::vector<Design> first = analysis->boundaries.empty() ? coverageDesigns(*analysis, rules.count * kCandidatesPerTile, params, rng)
                                                             : singleDesigns(*analysis, params, rng);
    GalleryAssembly g(std::move(first), int(analysis->boundaries.size()), rules, background);
    if (!analysis->boundaries.empty()) g.m_analysis = std::move(analysis);
    g.m_params = params;
    g.m_rng = rng;
    return g;
}

void GalleryAssembly::allowBuried(const Volume& volume, int field) {
    // The ball must fit the grid: where it reaches past the ends (a thin slab of thick slices),
    // the empty outside makes every voxel look near air.
    const auto& d = volume.dimensions();
    if (field < 0 || field >= volume.fieldCount() || std::min({d[0], d[1], d[2]}) < 4 * kBuriedRadius) return;
    m_buriedRange = volume.field(field).range();
}

std::vector<std::shared_ptr<const TransferFunction>> GalleryAssembly::previewRequests() const {
    std::vector<std::shared_ptr<const TransferFunction>> out;
    for (std::size_t i = m_previews.size(); i < m_candidates.size(); ++i) out.push_back(m_candidates[i].structure());
    return out;
}

void GalleryAssembly::setPreviews(const std::vector<QImage>& images, const std::vector<VisibilityHistogram>& visibility) {
    const std::size_t first = m_previews.size();
    for (const QImage& img : images) m_previews.push_back(LookSignature::of(img, m_background));
    if (!visibility.empty()) {
        m_revealed.resize(m_candidates.size());
        for (std::size_t k = 0; k < visibility.size() && first + k < m_candidates.size(); ++k)
            m_revealed[first + k] = revealedBy(m_candidates[first + k].tf, visibility[k]);
    }
    if (m_previews.size() < m_candidates.size()) return;
    if (m_analysis) {
        // The singles are in: find the dominant looks among them and combine the rest.
        std::vector<int> leaders, sizes;
        std::vector<int> groupOf(m_candidates.size(), -1);
        for (int i = 0; i < int(m_candidates.size()); ++i) {
            const auto& l = m_previews[std::size_t(i)];
            if (l.nearlyEmpty() || l.speckled()) continue;
            auto same = std::find_if(leaders.begin(), leaders.end(),
                                     [&](int k) { return lookCorrelation(m_previews[std::size_t(k)], l) >= m_rules.threshold; });
            if (same == leaders.end()) {
                groupOf[std::size_t(i)] = int(leaders.size());
                leaders.push_back(i);
                sizes.push_back(1);
            } else {
                groupOf[std::size_t(i)] = int(same - leaders.begin());
                ++sizes[std::size_t(same - leaders.begin())];
            }
        }
        // Dominant looks: the largest group, and any other holding a quarter of the clean singles.
        const int clean = std::accumulate(sizes.begin(), sizes.end(), 0);
        const int largest = sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
        std::vector<Emphasis> hiding;
        for (std::size_t i = 0; i < m_candidates.size(); ++i) {
            const int group = groupOf[i];
            if (group < 0) continue;
            const int size = sizes[std::size_t(group)];
            if (size > 1 && (size == largest || 4 * size >= clean)) hiding.push_back(m_candidates[i].emphasis.front());
        }
        const auto sameEmphasis = [](const Emphasis& x, const Emphasis& y) {
            return x.kind == y.kind && x.index == y.index && x.part == y.part && x.minOpacity == y.minOpacity;
        };
        const TfGenerationParameters params = m_params;
        auto allowed = [&](const Emphasis& t, int level) {
            const auto [lo, hi] = opacityLevel(params, level);
            Emphasis e = t;
            e.minOpacity = lo;
            e.maxOpacity = hi;
            return std::none_of(hiding.begin(), hiding.end(), [&](const Emphasis& h) { return sameEmphasis(h, e); });
        };
        const int wanted = std::max(0, m_rules.count * kCandidatesPerTile - int(m_candidates.size()));
        auto more = combinationDesigns(*m_analysis, wanted, m_params, m_rng, allowed);
        m_analysis.reset();
        m_candidates.insert(m_candidates.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
        if (m_previews.size() < m_candidates.size()) return;  // their previews come next
    }
    if (!m_revealRound && !m_revealed.empty()) {
        // A last round that reveals (issue 26): a candidate whose ranges hide one another (its
        // least visible range under a fifth of what it shows) again with its most visible range at
        // kRevealFactor of its opacity, so what lay behind shows through. Their own visibility then
        // groups them by what they reveal.
        m_revealRound = true;
        std::vector<Design> reveals;
        // One for every sixth tile at most: each costs a preview. Measured on ch2 and the CT, none
        // of them became a tile at two per tile or at one for every second (the buried designs
        // below did, on ch2); they stay for scans where lowering the occluder is what reveals.
        const std::size_t limit = std::size_t(std::max(1, m_rules.count / 6));
        for (std::size_t i = 0; i < m_candidates.size() && i < m_revealed.size() && reveals.size() < limit; ++i) {
            const Revealed& r = m_revealed[i];
            const auto most = r.most(), least = r.least();
            if (r.ranges.size() < 2 || !most || !least || least->share >= 0.2) continue;
            Design d = m_candidates[i];
            std::vector<ControlPoint> points = d.tf.points();
            for (ControlPoint& p : points)
                if (p.value >= most->range.min && p.value <= most->range.max) p.colour.a *= kRevealFactor;
            d.tf.setPoints(std::move(points));
            reveals.push_back(std::move(d));
        }
        m_variantOf.assign(m_candidates.size() + reveals.size(), -1);
        if (m_buriedRange && buriedDesignsAvailable()) addBuried(reveals);
        m_candidates.insert(m_candidates.end(), std::make_move_iterator(reveals.begin()), std::make_move_iterator(reveals.end()));
        if (m_previews.size() < m_candidates.size()) return;
    }
    select();
}

void GalleryAssembly::addBuried(std::vector<Design>& out) {
    // One candidate for each thing the previews make most visible (the first clean one to show it:
    // singles come first), buried from kBuriedLevel of its own normalised value: what of it lies
    // near air (the scalp's fat at the white matter's values) goes, the inside stays. Measured on
    // ch2 against a mask of what lies 10 mm under the head's surface (test_designers_real): its
    // white matter's buried design draws 76 % of what it shows from there (the 1D one 28 %); at
    // 0.6 of the value 54 %, at 0.85 79 % of a sparser picture. With the radius at 4 voxels, as the
    // Visibility designer's default, the scalp's fat passes for buried: 36 % at 0.8.
    const double span = m_buriedRange->span();
    if (!(span > 0)) return;
    std::vector<VisibleRange> targets;
    const std::size_t limit = std::size_t(std::max(1, m_rules.count / 3));
    for (std::size_t i = 0; i < m_candidates.size() && i < m_revealed.size() && targets.size() < limit; ++i) {
        const LookSignature& look = m_previews[i];
        const auto most = m_revealed[i].most();
        if (m_candidates[i].buried() || look.nearlyEmpty() || look.speckled() || !most) continue;
        if (std::any_of(targets.begin(), targets.end(), [&](const VisibleRange& t) {
                const Revealed a{{t}}, b{{*most}};
                return sameTarget(&a, &b);
            }))
            continue;
        targets.push_back(*most);
        const double own = std::clamp((0.5 * (most->range.min + most->range.max) - m_buriedRange->min) / span, 0.0, 1.0);
        Design d = m_candidates[i];
        d.buriedFrom = float(std::clamp(kBuriedLevel * own, 0.02, 0.9));
        m_variantOf.resize(std::max(m_variantOf.size(), m_candidates.size() + out.size() + 1), -1);
        m_variantOf[m_candidates.size() + out.size()] = int(i);
        out.push_back(std::move(d));
    }
}

void GalleryAssembly::select() {
    const Selection s = selectTiles(m_candidates, m_previews, m_boundaryCount, m_rules, m_revealed, m_variantOf);
    const std::size_t shown = std::min(s.tiles.size(), std::size_t(std::max(0, m_rules.count)));
    m_shown.assign(s.tiles.begin(), s.tiles.begin() + std::ptrdiff_t(shown));
    m_spare.assign(s.tiles.begin() + std::ptrdiff_t(shown), s.tiles.end());
    m_thumbnails.assign(m_shown.size(), QImage());
    m_protected.assign(m_shown.size(), false);
    for (std::size_t t = 0; t < m_shown.size(); ++t)
        m_protected[t] = m_shown[t].design < m_rules.reserved || m_candidates[std::size_t(m_shown[t].design)].singleBoundary() >= 0;
}

const Revealed* GalleryAssembly::revealed(int tile) const {
    if (tile < 0 || tile >= int(m_shown.size())) return nullptr;
    const std::size_t d = std::size_t(m_shown[std::size_t(tile)].design);
    return d < m_revealed.size() && !m_revealed[d].ranges.empty() ? &m_revealed[d] : nullptr;
}

std::vector<int> GalleryAssembly::pendingTiles() const {
    std::vector<int> out;
    for (int t = 0; t < int(m_shown.size()); ++t)
        if (m_thumbnails[std::size_t(t)].isNull()) out.push_back(t);
    return out;
}

void GalleryAssembly::setThumbnail(int tile, const QImage& image) {
    if (tile >= 0 && tile < int(m_thumbnails.size())) m_thumbnails[std::size_t(tile)] = image;
}

bool GalleryAssembly::settle() {
    if (!pendingTiles().empty()) return true;
    // A few rounds at most: each only removes looks, so this ends anyway; the cap bounds the cost.
    if (++m_rounds > 3) return false;
    std::vector<LookSignature> looks;
    for (const QImage& img : m_thumbnails) looks.push_back(LookSignature::of(img, m_background));
    std::vector<Tile> kept;
    std::vector<QImage> keptImages;
    std::vector<bool> keptProtected;
    std::vector<std::size_t> keptIndex;
    bool merged = false;
    for (std::size_t t = 0; t < m_shown.size(); ++t) {
        // Speckle or nothing at full size (the preview was too small to tell): dropped, unless it
        // is a boundary's one view or a parent.
        if (!m_protected[t] && (looks[t].speckled() || looks[t].nearlyEmpty())) {
            merged = true;
            continue;
        }
        std::size_t into = kept.size();
        if (!m_protected[t])
            for (std::size_t k = 0; k < kept.size(); ++k)
                if (lookCorrelation(looks[keptIndex[k]], looks[t]) >= m_rules.threshold &&
                    sameTarget(revealed(int(keptIndex[k])), revealed(int(t))) && design(int(keptIndex[k])).buried() == design(int(t)).buried()) {
                    into = k;
                    break;
                }
        if (into < kept.size()) {
            kept[into].members.insert(kept[into].members.end(), m_shown[t].members.begin(), m_shown[t].members.end());
            merged = true;
            continue;
        }
        kept.push_back(m_shown[t]);
        keptImages.push_back(m_thumbnails[t]);
        keptProtected.push_back(m_protected[t]);
        keptIndex.push_back(t);
    }
    // Spares take the freed places, in their order.
    while (int(kept.size()) < m_rules.count && !m_spare.empty()) {
        kept.push_back(m_spare.front());
        keptImages.emplace_back();
        keptProtected.push_back(false);
        m_spare.erase(m_spare.begin());
    }
    m_shown.swap(kept);
    m_thumbnails.swap(keptImages);
    m_protected.swap(keptProtected);
    return merged && !pendingTiles().empty();
}

GalleryAssembly buildGallery(GalleryAssembly g, QSize size, const ThumbnailRenderer& render, bool measure) {
    for (auto requests = g.previewRequests(); !requests.empty(); requests = g.previewRequests()) {
        std::vector<VisibilityHistogram> seen;
        const std::vector<QImage> images = render(requests, QSize(kPreviewSize, kPreviewSize), measure ? &seen : nullptr);
        g.setPreviews(images, seen);
    }
    do {
        const std::vector<int> pending = g.pendingTiles();
        std::vector<std::shared_ptr<const TransferFunction>> tfs;
        for (int t : pending) tfs.push_back(g.design(t).drawn());
        const std::vector<QImage> images = render(tfs, size, nullptr);
        for (std::size_t i = 0; i < pending.size() && i < images.size(); ++i) g.setThumbnail(pending[i], images[i]);
    } while (g.settle());
    return g;
}

}  // namespace tfd::genetic
