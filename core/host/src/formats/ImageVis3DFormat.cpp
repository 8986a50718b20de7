#include "BuiltInFormats.h"
#include "tfd/TfFormats.h"

#include <QTextStream>

#include <algorithm>
#include <cmath>

// ImageVis3D's .1dt: the entry count, then "r g b a" lines spanning the range end to end. It has
// no data units, so it maps through the data range given on import.

namespace tfd::formats {

namespace {

std::unique_ptr<TransferFunction1D> parseImageVis3D(const QByteArray& data, const TfReadOptions& options, QString* error) {
    QTextStream s(data);
    long long n = -1;
    s >> n;
    auto fail = [&](const QString& why) -> std::unique_ptr<TransferFunction1D> {
        if (error) *error = TfFormats::tr("ImageVis3D 1D TF: %1").arg(why);
        return nullptr;
    };
    if (s.status() != QTextStream::Ok || n < 2 || n > TransferFunction1D::kMaxTableSize)
        return fail(TfFormats::tr("the first number must be the entry count, from 2 to %1.").arg(TransferFunction1D::kMaxTableSize));
    std::vector<Rgba> table(static_cast<std::size_t>(n));
    for (auto& e : table) {
        s >> e.r >> e.g >> e.b >> e.a;
        if (s.status() != QTextStream::Ok) return fail(TfFormats::tr("the file ends before its %1 entries.").arg(n));
    }
    // Entry i stands for min + i / (n - 1) of the range: the first and last entries sit on its ends.
    const ValueRange r = options.range.value_or(ValueRange{0.0, double(n - 1)});
    std::vector<ControlPoint> pts;
    for (long long i = 0; i < n; ++i) pts.push_back({r.min + r.span() * double(i) / double(n - 1), table[std::size_t(i)]});
    return makeTf(std::move(pts), r, int(n));
}

QByteArray writeImageVis3D(const TransferFunction1D& tf) {
    // ImageVis3D keeps one entry per data value (4096 for 12-bit CT): one per unit of the range, up
    // to 4096, so integer-valued points land on entries exactly.
    const int n = int(std::clamp(std::lround(tf.range().span()) + 1, long(tf.tableSize()), 4096L));
    QString out = QString::number(n) + QLatin1Char('\n');
    for (int i = 0; i < n; ++i) {
        const Rgba c = tf.evaluate(tf.range().min + tf.range().span() * i / (n - 1));
        out += QStringLiteral("%1 %2 %3 %4\n").arg(fmt(c.r), fmt(c.g), fmt(c.b), fmt(c.a));
    }
    return out.toUtf8();
}

}  // namespace

TfFileFormat imageVis3DFormat() {
    OneDimensionalCodec c;
    c.name = QStringLiteral("imagevis3d");
    c.suffixes = {QStringLiteral(".1dt")};
    c.filter = TfFormats::tr("ImageVis3D (*.1dt)");
    c.parse = parseImageVis3D;
    c.serialise = [](const TransferFunction1D& tf, const TfWriteOptions&) { return writeImageVis3D(tf); };
    c.losses = [](const TransferFunction1D&) {
        return QStringList{TfFormats::tr("the control points: the file holds a table, one entry per data unit up to 4096, without data units")};
    };
    c.keepsTableSize = true;
    return oneDimensionalFormat(c);
}

}  // namespace tfd::formats
