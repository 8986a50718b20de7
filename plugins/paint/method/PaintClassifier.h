#pragma once
// The classifier behind "paint what you want" (Tzeng, Lum and Ma 2005): trained on the painted
// voxels' features, it gives every voxel the probability that it is what the user kept.
//
// Why a small neural network (one hidden layer of 16 ReLU units, sigmoid output), and why this
// input transform:
//   - Kept tissue is usually a band in the middle of the values (brain between CSF and bone, a
//     contrast-filled vessel between soft tissue and bone), which no linear model separates; a
//     16-unit layer represents bands and their interplay with gradient and local statistics.
//   - Classifying the 1 mm CT is 36 M voxels: the network is a 16 x F matrix product per block of
//     voxels (Eigen), about 150 multiply-adds a voxel and no branches; a random forest of useful
//     size is hundreds of unpredictable branches a voxel, several times slower here.
//   - Retraining after a stroke starts from the last weights (a warm start), so it converges in a
//     fraction of the first training's epochs.
//   - Features are 16-bit normalised (VoxelFeatures.h, as the SOM's). Each enters the network
//     twice: as it is, and relative to the kept voxels, tanh((x - mean) / (2 spread)) with the mean
//     and spread of the painted keep voxels. Brain and soft tissue 10 HU apart in a 2,000 HU range
//     are 0.005 apart on the first input, which a network resolves only with weights of thousands,
//     and several units apart on the second. (A quantile transform over the painted voxels was
//     tried first: it expands the classes and squeezes the gaps between them to nothing, where the
//     boundary lies.) Both are per-feature tables of the 16-bit word, so classifying costs lookups
//     and one 16 x 2F matrix product per voxel. Means, spreads, weights and the features'
//     normalisation ranges are the model: applied to another volume of the same modality, its
//     features are normalised with the saved ranges restated in its units.

#include "tfd/DerivedData.h"
#include "tfd/JobRunner.h"
#include "tfd/VoxelFeatures.h"

#include <QJsonObject>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace tfd::paint {

struct ClassifierModel {
    static constexpr int kHidden = 16;

    features::FeatureParameters features;
    // The SDK's features are normalised over the volume's own value range (the scalar and local
    // mean to [0, 1], derivatives and spreads per unit of it): the training volume's range, in data
    // units, lets rangesOver() restate the normalisation for another volume.
    ValueRange primaryRange;
    std::vector<ValueRange> ranges;           // per feature: raw values at 0 and 1
    std::vector<float> keepMean, keepSpread;  // per feature, of the keep voxels, in [0, 1] units
    std::vector<float> w1, b1, w2;            // kHidden x 2F (row-major), kHidden, kHidden
    float b2 = 0.f;

    int featureCount() const { return int(features.attributes.size()); }
    int inputCount() const { return 2 * featureCount(); }
    bool isTrained() const { return !w1.empty(); }
    bool operator==(const ClassifierModel&) const = default;

    QJsonObject toJson() const;
    static std::optional<ClassifierModel> fromJson(const QJsonObject& json, QString* error);
    // A short hash of the model, naming its probability volume in the derived data.
    QString fingerprint() const;
    // The features' normalisation ranges for `volume`: the saved ones restated in its normalised
    // units, so a value means the same in data units (HU) as it did on the training volume.
    std::vector<ValueRange> rangesOver(const Volume& volume) const;
};

// The features the classifier reads: value, gradient magnitude, second derivative, local mean
// and standard deviation at radii 1 and 3, the occlusion field when the document has one, and
// every further field of a multivariate volume.
features::FeatureParameters defaultFeatures(const Volume& volume, bool occlusion);

// A volume's features: taken from the store when there (keyed by the parameters and ranges),
// otherwise computed and stored; `store` may be null.
std::shared_ptr<const features::FeatureSet> voxelFeatures(DerivedData* store, const std::shared_ptr<const Volume>& volume,
                                                          const features::FeatureParameters& parameters, const std::vector<ValueRange>& ranges = {},
                                                          JobControl* control = nullptr);

// Besides the painted voxels, voxels drawn at random from the whole volume train as hidden with a
// small share of the weight: a prior that what the user never painted is not what they keep. Without
// it, values between the painted classes (the lung between painted air and fat) get whatever the
// network extrapolates; with it they default to hidden, while the painted keep voxels, 2 to 4 times
// the weight, win where they are (the kept tissue is a small part of most volumes, so few of the
// random voxels contradict them).
struct TrainingOptions {
    int maxPerClass = 6000;        // painted voxels drawn per class (seeded); more adds time, not accuracy
    double backgroundShare = 0.2;  // of the loss: random unpainted voxels taken as hidden
    int epochs = 0;                // 0: 500 from scratch, 150 from a previous model
    std::uint64_t seed = 1;
};

struct TrainingResult {
    ClassifierModel model;
    double accuracy = 0.0;  // on the painted voxels it trained on
    double loss = 0.0;      // class-balanced cross-entropy at the end
    int epochs = 0;
    std::size_t keepSamples = 0, hideSamples = 0;
};

// Trains on the features (of `volume`) at the keep and hide voxels; `start` (a model with the same features)
// warm-starts it. Throws VolumeError without voxels of both classes.
TrainingResult train(const Volume& volume, const features::FeatureSet& features, const std::vector<std::size_t>& keep,
                     const std::vector<std::size_t>& hide, const ClassifierModel* start, const TrainingOptions& options = {},
                     JobControl* control = nullptr);

// The probability volume: UInt16 over [0, 1], one component. All cores; cancellable.
std::shared_ptr<DerivedField> classify(const features::FeatureSet& features, const ClassifierModel& model, JobControl* control = nullptr);

// The derived data's key of a model's probability volume ("paint-probability:<fingerprint>").
QString probabilityKey(const ClassifierModel& model);

// The model's probability volume over `volume`: from the store, or its features computed (with
// the model's saved normalisation), classified and stored. `store` may be null.
std::shared_ptr<const DerivedField> probability(DerivedData* store, const std::shared_ptr<const Volume>& volume, const ClassifierModel& model,
                                                JobControl* control = nullptr);

}  // namespace tfd::paint
