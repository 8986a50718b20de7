#pragma once
// The SOM designer's voxel signatures are the SDK's voxel features (VoxelFeatures.h): the names
// the map designer has always used, for the feature set the paint classifier shares.

#include "tfd/VoxelFeatures.h"

namespace tfd::som {

using SomAttribute = features::Attribute;
using SomAttributeSpec = features::AttributeSpec;
using SignatureParameters = features::FeatureParameters;
using Signatures = features::FeatureSet;
using features::growBackground;

inline QString somAttributeName(const SomAttributeSpec& spec) { return features::attributeName(spec); }
inline std::optional<SomAttributeSpec> parseSomAttribute(const QString& name) { return features::parseAttribute(name); }

}  // namespace tfd::som
