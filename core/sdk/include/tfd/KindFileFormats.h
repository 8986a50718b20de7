#pragma once
#include "tfd/tfcore_export.h"
/// \file
/// Other tools' files for a plugin's TF kind. The shell's TF import and export and `tf convert`
/// know the 1D formats themselves; a format that only a plugin's kind can hold (ParaView's 2D
/// boxes for the 2D designer, 3D Slicer's gradient opacity as a separable 2D TF) is registered
/// here by that plugin, with its kind, and goes when the kind is unregistered.

#include "tfd/TransferFunction1D.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace tfd {

/// A file format that reads into and writes from one TF kind.
struct TFCORE_EXPORT KindFileFormat {
    QString name;          ///< for `tf convert --format` and messages: "paraview-2d"
    QString kind;          ///< the kind it reads into and writes from
    QStringList suffixes;  ///< lower case, matched at the end of the file name: ".pvsm"
    QString filter;        ///< for file dialogs: "ParaView 2D transfer function (*.pvsm *.py)"
    /// Reads a file's bytes; null with `error` set when they are not the format or hold no TF.
    std::function<std::unique_ptr<TransferFunction>(const QByteArray& bytes, QString* error)> read;
    /// Writes a TF of `kind`; nullopt with `error` set when the format cannot hold this one.
    /// Empty for a format that is read only.
    std::function<std::optional<QByteArray>(const TransferFunction& tf, QString* error)> write;

    /// Adds (or replaces, by name) a format. Thread-safe, as the kind registry is.
    static void add(KindFileFormat format);
    /// Formats of `kind` go with it (TransferFunction::unregisterKind calls this).
    static void removeKind(const QString& kind);
    static std::optional<KindFileFormat> forPath(const QString& path);
    static std::optional<KindFileFormat> byName(const QString& name);
    static std::vector<KindFileFormat> all();
};

/// (gradient magnitude per mm, opacity) points: 3D Slicer's gradient opacity.
using GradientOpacityCurve = std::vector<std::pair<double, float>>;

/// The kind that holds a 1D TF times an opacity over the gradient magnitude (3D Slicer's volume
/// property), both ways. At most one is registered; without it the gradient opacity of a Slicer
/// file is dropped on import, as a 1D TF cannot hold it.
struct TFCORE_EXPORT SeparableGradientKind {
    QString kind;
    std::function<std::unique_ptr<TransferFunction>(const TransferFunction1D& value, const GradientOpacityCurve& gradient)> make;
    /// The parts of a TF of `kind`; nullopt with `why` set when it holds more than that.
    std::function<std::optional<std::pair<TransferFunction1D, GradientOpacityCurve>>(const TransferFunction& tf, QString* why)> split;

    static void set(SeparableGradientKind kind);
    static std::optional<SeparableGradientKind> current();
};

}  // namespace tfd
