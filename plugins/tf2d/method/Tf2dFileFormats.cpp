#include "Tf2dFileFormats.h"

#include "tfd/SlicerVolumeProperty.h"
#include "tfd/TfFileFormat.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <QXmlStreamReader>

#include <algorithm>
#include <cmath>

namespace tfd::tf2d {

namespace {

// The context lupdate gives a free tr() in this namespace.
QString tr(const char* text) { return QCoreApplication::translate("tfd::tf2d", text); }

constexpr int kBoxValues = 8;  // x, y, width, height, r, g, b, alpha

// Boxes (eight numbers each) into a TF over value x `y`.
std::unique_ptr<TransferFunction2D> fromBoxes(const std::vector<double>& values, const Attribute& y, QString* error) {
    if (values.empty() || values.size() % kBoxValues != 0) {
        if (error)
            *error = values.empty() ? tr("it holds no 2D transfer function boxes.")
                                    : tr("its Boxes hold %1 numbers, not a multiple of 8 (x, y, width, height, r, g, b, alpha).").arg(values.size());
        return nullptr;
    }
    std::vector<Widget> widgets;
    for (std::size_t i = 0; i < values.size(); i += kBoxValues) {
        const double* b = values.data() + i;
        if (!std::all_of(b, b + kBoxValues, [](double v) { return std::isfinite(v); }) || b[2] <= 0 || b[3] <= 0) {
            if (error) *error = tr("box %1 is not a box (a size that is not positive, or a number that is not finite).").arg(i / kBoxValues + 1);
            return nullptr;
        }
        Widget w;
        w.shape = Widget::Shape::Rectangle;
        w.x0 = b[0], w.x1 = b[0] + b[2], w.y0 = b[1], w.y1 = b[1] + b[3];
        w.colour = {float(std::clamp(b[4], 0.0, 1.0)), float(std::clamp(b[5], 0.0, 1.0)), float(std::clamp(b[6], 0.0, 1.0)),
                    float(std::clamp(b[7], 0.0, 1.0))};
        widgets.push_back(w);
    }
    auto tf = std::make_unique<TransferFunction2D>();
    tf->setAttributes({Attribute::Kind::Value, 0}, y);
    tf->setKernel(0.0);  // ParaView's gradient is the mapper's unsmoothed central difference
    tf->setWidgets(std::move(widgets));
    return tf;
}

std::vector<double> numbersIn(const QString& list) {
    std::vector<double> out;
    for (const QString& item : list.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double v = item.trimmed().toDouble(&ok);
        if (ok) out.push_back(v);
    }
    return out;
}

}  // namespace

std::unique_ptr<TransferFunction2D> readParaViewState(const QByteArray& xml, QString* error) {
    QXmlStreamReader reader(xml);
    std::vector<double> boxes;
    bool inTf2d = false, inBoxes = false, found = false, gradient = true;
    QString property;
    while (!reader.atEnd()) {
        reader.readNext();
        if (reader.isStartElement()) {
            const auto a = reader.attributes();
            if (reader.name() == QLatin1String("Proxy"))
                inTf2d = a.value("type") == QLatin1String("TransferFunction2D");
            else if (reader.name() == QLatin1String("Property")) {
                property = a.value("name").toString();
                inBoxes = inTf2d && property == QLatin1String("Boxes") && !found;
            } else if (reader.name() == QLatin1String("Element")) {
                if (inBoxes) boxes.push_back(a.value("value").toDouble());
                // A representation drawing the 2D TF over the second array, not the gradient.
                if (property == QLatin1String("UseGradientForTransfer2D") && a.value("value") == QLatin1String("0")) gradient = false;
            }
        } else if (reader.isEndElement()) {
            if (reader.name() == QLatin1String("Property") && inBoxes) found = !boxes.empty(), inBoxes = false;
            if (reader.name() == QLatin1String("Proxy")) inTf2d = false;
        }
    }
    if (reader.hasError()) {
        if (error) *error = tr("not a ParaView state file (XML error at line %1: %2).").arg(reader.lineNumber()).arg(reader.errorString());
        return nullptr;
    }
    return fromBoxes(boxes, gradient ? Attribute{Attribute::Kind::GradientMagnitude, 0} : Attribute{Attribute::Kind::Field, 1}, error);
}

std::unique_ptr<TransferFunction2D> readParaViewPython(const QByteArray& script, QString* error) {
    // "<name>.Boxes = [ ... ]" as ParaView's Python state and trace write it (the list may span
    // lines); the first non-empty one.
    static const QRegularExpression boxes(QStringLiteral("\\.Boxes\\s*=\\s*\\[([^\\]]*)\\]"));
    static const QRegularExpression noGradient(QStringLiteral("\\.UseGradientForTransfer2D\\s*=\\s*0"));
    const QString text = QString::fromUtf8(script);
    std::vector<double> values;
    for (auto it = boxes.globalMatch(text); it.hasNext() && values.empty();) values = numbersIn(it.next().captured(1));
    return fromBoxes(
        values, noGradient.match(text).hasMatch() ? Attribute{Attribute::Kind::Field, 1} : Attribute{Attribute::Kind::GradientMagnitude, 0}, error);
}

std::optional<QByteArray> writeParaViewPython(const TransferFunction2D& tf, QString* error) {
    auto refuse = [&](const QString& why) {
        if (error) *error = why;
        return std::nullopt;
    };
    if (tf.x().kind != Attribute::Kind::Value || (tf.y().kind != Attribute::Kind::GradientMagnitude && tf.y().kind != Attribute::Kind::Field))
        return refuse(tr("ParaView's 2D TF is over value x gradient magnitude or value x a second array; this one is over %1 x %2.")
                          .arg(tf.x().name(), tf.y().name()));
    if (tf.separable()) return refuse(tr("ParaView's 2D TF holds boxes only; this one has a separable part (save it for 3D Slicer, .vp)."));
    if (tf.widgets().empty()) return refuse(tr("it has no widgets, and ParaView's 2D TF is its boxes."));
    QStringList numbers;
    double left = 0, right = 0, top = 0, bottom = 0;
    for (std::size_t i = 0; i < tf.widgets().size(); ++i) {
        const Widget& w = tf.widgets()[i];
        if (w.shape != Widget::Shape::Rectangle || w.falloff > 0.f)
            return refuse(tr("ParaView's 2D TF holds flat boxes; widget %1 is a %2.")
                              .arg(i + 1)
                              .arg(w.shape == Widget::Shape::Triangle   ? tr("triangle")
                                   : w.shape == Widget::Shape::Gaussian ? tr("Gaussian")
                                                                        : tr("rectangle with a falloff")));
        for (double v : {w.x0, w.y0, w.x1 - w.x0, w.y1 - w.y0, double(w.colour.r), double(w.colour.g), double(w.colour.b), double(w.colour.a)})
            numbers << QString::number(v, 'g', 17);
        left = i == 0 ? w.x0 : std::min(left, w.x0), right = i == 0 ? w.x1 : std::max(right, w.x1);
        bottom = i == 0 ? w.y0 : std::min(bottom, w.y0), top = i == 0 ? w.y1 : std::max(top, w.y1);
    }
    const bool gradient = tf.y().kind == Attribute::Kind::GradientMagnitude;
    QString s;
    s += QStringLiteral(
        "# A 2D transfer function from TF Designer, for ParaView 5.11 or later: File > Load State\n"
        "# (Python state file) or pvpython, with the volume to draw as the active source.\n"
        "from paraview.simple import *\n"
        "source = GetActiveSource()\n"
        "view = GetActiveViewOrCreate('RenderView')\n"
        "display = GetDisplayProperties(source, view) if source else None\n"
        "array = display.ColorArrayName[1] if display is not None and display.ColorArrayName[1] else 'ImageFile'\n"
        "tf2d = GetTransferFunction2D(array)\n");
    s += QStringLiteral("tf2d.Boxes = [%1]\n").arg(numbers.join(QStringLiteral(", ")));
    // The boxes' extent, as ParaView grows it to the data on Apply.
    s += QStringLiteral("tf2d.Range = [%1, %2, %3, %4]\n")
             .arg(QString::number(left, 'g', 17), QString::number(right, 'g', 17), QString::number(std::min(0.0, bottom), 'g', 17),
                  QString::number(top, 'g', 17));
    s += QStringLiteral("tf2d.ScalarRangeInitialized = 1\n");
    s += QStringLiteral(
             "if display is not None:\n"
             "    display.SetRepresentationType('Volume')\n"
             "    display.TransferFunction2D = tf2d\n"
             "    display.UseTransfer2D = 1\n"
             "    display.UseGradientForTransfer2D = %1\n")
             .arg(gradient ? 1 : 0);
    return s.toUtf8();
}

namespace {

const TransferFunction2D* as2d(const TransferFunction& tf) { return dynamic_cast<const TransferFunction2D*>(&tf); }

TfFileFormat paraViewBoxesFormat() {
    TfFileFormat f;
    f.name = QStringLiteral("paraview-2d");
    f.kind = TransferFunction2D::kindName();
    f.suffixes = {QStringLiteral(".pvsm"), QStringLiteral(".py")};
    f.filter = tr("ParaView 2D transfer function (*.pvsm *.py)");
    f.read = [](const QByteArray& bytes, const TfReadOptions&, QString* error) -> std::unique_ptr<TransferFunction> {
        if (bytes.trimmed().startsWith('<')) return readParaViewState(bytes, error);
        return readParaViewPython(bytes, error);
    };
    f.write = [](const TransferFunction& tf, const TfWriteOptions&, QString* error) -> std::optional<QByteArray> {
        const auto* two = as2d(tf);
        if (!two) return std::nullopt;
        return writeParaViewPython(*two, error);
    };
    return f;
}

// 3D Slicer's volume property with its gradient opacity: a separable 2D TF, a 1D TF over the value
// times an opacity over the gradient magnitude. Asked before the host's 1D Slicer formats (which
// drop the gradient opacity); a file whose gradient opacity changes nothing reads as a 1D TF.
TfFileFormat slicerGradientFormat(SlicerVolumeProperty::Layout layout) {
    const bool vp = layout == SlicerVolumeProperty::Layout::Vp;
    TfFileFormat f;
    f.name = vp ? QStringLiteral("slicer-vp") : QStringLiteral("slicer-json");
    f.kind = TransferFunction2D::kindName();
    f.priority = 1;
    f.suffixes = {vp ? QStringLiteral(".vp") : QStringLiteral(".vp.json")};
    f.filter = vp ? tr("3D Slicer volume property (*.vp)") : tr("3D Slicer volume property JSON (*.vp.json)");
    f.read = [layout](const QByteArray& bytes, const TfReadOptions& options, QString* error) -> std::unique_ptr<TransferFunction> {
        GradientOpacityCurve gradient;
        std::unique_ptr<TransferFunction1D> value = SlicerVolumeProperty::read(bytes, layout, options.range, error, &gradient);
        if (!value || SlicerVolumeProperty::isTrivial(gradient)) return value;
        auto tf = std::make_unique<TransferFunction2D>();
        tf->setKernel(0.0);  // Slicer's gradients are unsmoothed central differences
        tf->setSeparable(TransferFunction2D::Separable{*value, gradient});
        return tf;
    };
    f.write = [layout](const TransferFunction& tf, const TfWriteOptions& options, QString* error) -> std::optional<QByteArray> {
        const auto* two = as2d(tf);
        if (!two || !two->separable() || !two->widgets().empty() || two->x().kind != Attribute::Kind::Value ||
            two->y().kind != Attribute::Kind::GradientMagnitude) {
            if (error)
                *error = tr(
                    "3D Slicer holds a 1D TF with a gradient opacity; only a separable 2D TF over value x gradient magnitude without "
                    "widgets is that (save it as TF Designer .json).");
            return std::nullopt;
        }
        return SlicerVolumeProperty::write(two->separable()->value, layout, &two->separable()->secondOpacity,
                                           options.shading ? &*options.shading : nullptr);
    };
    return f;
}

}  // namespace

void registerFileFormats() {
    TfFileFormat::add(paraViewBoxesFormat());
    TfFileFormat::add(slicerGradientFormat(SlicerVolumeProperty::Layout::Vp));
    TfFileFormat::add(slicerGradientFormat(SlicerVolumeProperty::Layout::Json));
}

}  // namespace tfd::tf2d
