#pragma once
// A one-dimensional TF over the data's real value range (Hounsfield units for CT). Its shared
// representation is a sorted list of RGBA control points, linearly interpolated; the lookup
// table of N entries is computed from it lazily, at bin centres. Editing the table directly (as
// the genetic designer does, table entries being its genes) replaces the points by one point per
// bin centre, so both views stay exact and every editor can keep working on the result.

#include "tfd/TransferFunction.h"
#include "tfd/Volume.h"

#include <vector>

namespace tfd {

struct ControlPoint {
    double value = 0.0;  // data value, in the units of the volume
    Rgba colour;         // colour.a is the opacity
    bool operator==(const ControlPoint&) const = default;
};

class TFCORE_EXPORT TransferFunction1D final : public TransferFunction {
    Q_DECLARE_TR_FUNCTIONS(tfd::TransferFunction1D)

public:
    static constexpr int kDefaultTableSize = 256;
    static constexpr int kMinTableSize = 2;
    static constexpr int kMaxTableSize = 65536;
    static QString kindName() { return QStringLiteral("tf1d"); }

    explicit TransferFunction1D(ValueRange range = {0.0, 1.0}, int tableSize = kDefaultTableSize);

    // The first TF for a field: the modality's default preset (Presets.h): for CT in Hounsfield
    // units clear air and fat, faint soft tissue, red contrast and opaque bone; otherwise a ramp.
    static TransferFunction1D defaultFor(const ScalarField& field, const QString& modality = {}, int tableSize = kDefaultTableSize);

    QString kind() const override { return kindName(); }
    std::unique_ptr<TransferFunction> clone() const override;
    QJsonObject toJson() const override;
    bool equals(const TransferFunction& other) const override;
    /// A Table1D over field() spanning range().
    Classification classify(const ClassifyContext& context) const override;
    std::unique_ptr<TransferFunction1D> toOneDimensional(const ClassifyContext* context) const override;
    /// A 1D TF that draws as `table` does: one point per entry at its bin centre, over its field.
    static std::unique_ptr<TransferFunction1D> fromTable(const Table1D& table);
    static std::unique_ptr<TransferFunction1D> fromJson1D(const QJsonObject& json, QString* error);

    // The field of the volume it applies to (0: the primary field).
    int field() const { return m_field; }
    void setField(int field) { m_field = field < 0 ? 0 : field; }
    const ValueRange& range() const { return m_range; }
    void setRange(ValueRange range);  // control points keep their data values
    int tableSize() const { return m_tableSize; }
    void setTableSize(int size);  // clamped to [kMinTableSize, kMaxTableSize]

    const std::vector<ControlPoint>& points() const { return m_points; }
    void setPoints(std::vector<ControlPoint> points);  // sorted by value; non-finite points dropped
    int addPoint(ControlPoint point);                  // returns the index where it landed
    int movePoint(int index, ControlPoint point);      // returns the new index after re-sorting
    void removePoint(int index);

    // Piecewise-linear colour and opacity at a data value; constant beyond the end points;
    // fully transparent black when there are no points.
    Rgba evaluate(double value) const;

    double binCentre(int bin) const;
    int binOf(double value) const;  // clamped to [0, tableSize - 1]
    const std::vector<Rgba>& table() const;
    void setTable(const std::vector<Rgba>& table);  // size becomes the table size

private:
    ValueRange m_range;
    int m_field = 0;
    int m_tableSize;
    std::vector<ControlPoint> m_points;
    mutable std::vector<Rgba> m_table;  // cache; empty when stale
};

}  // namespace tfd
