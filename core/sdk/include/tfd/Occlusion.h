#pragma once
/// @file
/// The occlusion spectrum's per-voxel ambient occlusion (Correa and Ma, "The occlusion spectrum for
/// volume classification and visualization", IEEE TVCG 15(6), 2009): the mean occupancy of the
/// voxels within a sphere of radius r around each voxel. A voxel deep inside a dense structure has
/// occlusion near its occupancy; one on a thin shell or in a cavity, much less. Used as a second TF
/// axis (value x occlusion) it separates structures of one value that value x gradient cannot.
///
/// The sphere is in voxel steps (index units, as the paper's r), offsets (dx, dy, dz) with
/// dx^2 + dy^2 + dz^2 <= r^2; outside the grid counts as empty (a zero-padded mean). Occupancy is
/// the field's value normalised over its range (the paper's linear ramp) unless a table over the
/// normalised 16-bit words gives another (a TF's opacity: the opacity-weighted occupancy). Computed
/// plane by plane with running sums along x over a ring of 2r + 1 planes: about (pi r^2) additions
/// per voxel and a few megabytes, whatever the volume's size.

#include "tfd/DerivedData.h"
#include "tfd/Volume.h"
#include "tfd/tfcore_export.h"

#include <memory>
#include <vector>

namespace tfd {
class JobControl;
}

namespace tfd::derived {

/// The key of a field's occlusion in the document's derived data ("occlusion:f0"): one per field,
/// whatever its radius and occupancy (its meta says which), so a 2D TF's axis names one thing.
TFCORE_EXPORT QString occlusionKey(int field);

struct OcclusionParameters {
    int field = 0;
    int radius = 4;  ///< voxels, 1 to 32
    /// 65536 entries: occupancy of each normalised word; empty: word / 65535 (the linear ramp).
    std::vector<float> occupancy;
    QString occupancyName = QStringLiteral("value");  ///< for the description and meta ("value", "opacity")
};

/// Computes the field (UInt16 over [0, 1], persistent: saved with the session). All cores;
/// cancellable through `control` (throws JobCancelled).
TFCORE_EXPORT std::shared_ptr<DerivedField> computeOcclusion(const Volume& volume, const OcclusionParameters& parameters,
                                                             JobControl* control = nullptr);

/// The store's occlusion of the field when it was made with these parameters' radius and
/// occupancy name; otherwise computed and stored in its place. `store` may be null.
TFCORE_EXPORT std::shared_ptr<const DerivedField> occlusion(DerivedData* store, const std::shared_ptr<const Volume>& volume,
                                                            const OcclusionParameters& parameters, JobControl* control = nullptr);

/// The key of a field's occlusion at a fixed radius, with the linear ramp ("occlusion:f0:r12"):
/// what a TF axis that names its radius reads, beside the Visibility designer's one per field.
TFCORE_EXPORT QString occlusionKey(int field, int radius);

/// From this radius up, occlusionAtRadius() works on the grid coarsened by 2.
inline constexpr int kCoarseOcclusionRadius = 8;

/// The field's occlusion at `radius` (1 to 32) with the linear ramp: the store's under
/// occlusionKey(field, radius), or computed and stored. From kCoarseOcclusionRadius up it is
/// computed over 2 x 2 x 2 means at half the radius and interpolated back (trilinear): a ball that
/// wide averages away what the coarser grid loses, at about a sixteenth of the cost (a block of
/// ch2, r = 12: within 0.019 of the full computation, 0.0025 on average; test_designers_real).
/// `store` may be null.
TFCORE_EXPORT std::shared_ptr<const DerivedField> occlusionAtRadius(DerivedData* store, const std::shared_ptr<const Volume>& volume, int field,
                                                                    int radius, JobControl* control = nullptr);

/// The occlusion a designer's axis or signature reads: the store's, whatever its radius and
/// occupancy (the Visibility designer's choice), else computed with the default parameters and
/// stored. `store` may be null.
TFCORE_EXPORT std::shared_ptr<const DerivedField> anyOcclusion(DerivedData* store, const std::shared_ptr<const Volume>& volume, int field,
                                                               JobControl* control = nullptr);

}  // namespace tfd::derived
