#include "BuiltInFormats.h"
#include "tfd/TfFormats.h"

namespace tfd::formats {

QString fmt(double v) { return QString::number(v, 'g', 10); }

std::unique_ptr<TransferFunction1D> makeTf(std::vector<ControlPoint> points, std::optional<ValueRange> range, int tableSize) {
    const ValueRange r = range ? *range : points.empty() ? ValueRange{0.0, 1.0} : ValueRange{points.front().value, points.back().value};
    auto tf = std::make_unique<TransferFunction1D>(r, tableSize);
    tf->setPoints(std::move(points));
    return tf;
}

TfFileFormat oneDimensionalFormat(const OneDimensionalCodec& codec) {
    TfFileFormat f;
    f.name = codec.name;
    f.suffixes = codec.suffixes;
    f.filter = codec.filter;
    f.read = [parse = codec.parse](const QByteArray& bytes, const TfReadOptions& options, QString* error) -> std::unique_ptr<TransferFunction> {
        return parse(bytes, options, error);
    };
    f.holds = [](const TransferFunction& tf, const ClassifyContext* context) { return tf.toOneDimensional(context) != nullptr; };
    f.write = [serialise = codec.serialise](const TransferFunction& tf, const TfWriteOptions& options, QString* error) -> std::optional<QByteArray> {
        // A kind with one colour per value goes as its 1D table; any other is refused by name.
        if (const auto one = tf.toOneDimensional(options.context)) return serialise(*one, options);
        if (error)
            *error = TfFormats::tr(
                         "only one-dimensional transfer functions can be written for other tools; this one is of kind \"%1\" "
                         "(save it as TF Designer .json).")
                         .arg(tf.kind());
        return std::nullopt;
    };
    f.cannotHold = [losses = codec.losses, keepsTableSize = codec.keepsTableSize](const TransferFunction& tf, const ClassifyContext* context) {
        QStringList lost;
        const std::unique_ptr<TransferFunction1D> one = tf.toOneDimensional(context);
        if (!one) return lost;  // write refuses it, saying why
        if (tf.kind() != one->kind())
            lost << TfFormats::tr("the kind \"%1\": it is written as its 1D table (%2 points)").arg(tf.kind()).arg(one->points().size());
        if (one->field() != 0) lost << TfFormats::tr("which field it colours (field %1): the file applies to the first field").arg(one->field());
        if (one->tableSize() != TransferFunction1D::kDefaultTableSize && !keepsTableSize)
            lost << TfFormats::tr("the lookup table size (%1 entries)").arg(one->tableSize());
        if (losses) lost << losses(*one);
        return lost;
    };
    return f;
}

}  // namespace tfd::formats
