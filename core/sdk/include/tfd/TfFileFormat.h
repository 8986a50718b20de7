#pragma once
#include "tfd/tfcore_export.h"
/// \file
/// One registry for every TF file format: TF Designer's own, the other tools' 1D formats the host
/// registers (ParaView, 3D Slicer, ImageVis3D, Voreen, Inviwo), and the formats a plugin registers
/// with its kind (ParaView's 2D boxes, Slicer's gradient opacity as a 2D TF, the template's
/// bands). A format turns bytes into a TF and back and says what it cannot hold; opening the
/// file, the size guard and the atomic write are the host's (TfFormats), done once for all.

#include "tfd/SlicerVolumeProperty.h"
#include "tfd/TransferFunction.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace tfd {

/// What a reader may need besides the bytes.
struct TfReadOptions {
    /// The data range, for formats without data units (ImageVis3D, normalised Voreen and Inviwo
    /// positions); when given, the TF read spans it.
    std::optional<ValueRange> range;
    /// Which map of a file of several (a ParaView preset file); empty: the first.
    QString mapName;
};

/// What a writer may need besides the TF.
struct TfWriteOptions {
    /// The volume the TF is designed for: a kind that is a 1D table only over a volume
    /// (TransferFunction::toOneDimensional) needs it to go to a 1D format. Null: none.
    const ClassifyContext* context = nullptr;
    /// The render's shading, for formats that keep it with the TF (3D Slicer); empty: the format's usual.
    std::optional<SlicerShading> shading;
};

/// A file format: a name, the file names it claims, and read, write and what it cannot hold.
struct TFCORE_EXPORT TfFileFormat {
    QString name;          ///< for `tf convert --format` and messages: "paraview-2d"
    QStringList suffixes;  ///< lower case, matched at the end of the file name: ".pvsm"
    QString filter;        ///< for file dialogs: "ParaView 2D transfer function (*.pvsm *.py)"
    /// The kind that registered it: it goes when that kind is unregistered. Empty for the host's.
    QString kind;
    /// Among formats claiming the same suffix, or the same name, the higher is asked first: a
    /// plugin's Slicer format (1) reads a gradient opacity the host's (0) would drop.
    int priority = 0;
    /// Reads a file's bytes; null with `error` set when they are not the format or hold no TF.
    /// Empty for a format that is written only.
    std::function<std::unique_ptr<TransferFunction>(const QByteArray& bytes, const TfReadOptions& options, QString* error)> read;
    /// Whether `write` takes this TF. Empty: the TFs of `kind`.
    std::function<bool(const TransferFunction& tf, const ClassifyContext* context)> holds;
    /// Writes a TF it holds; nullopt with `error` set when it cannot. Empty for a read-only format.
    std::function<std::optional<QByteArray>(const TransferFunction& tf, const TfWriteOptions& options, QString* error)> write;
    /// What writing `tf` loses, one phrase each (empty: nothing, or no such function).
    std::function<QStringList(const TransferFunction& tf, const ClassifyContext* context)> cannotHold;

    /// Whether this format's `write` takes `tf`.
    bool canWrite(const TransferFunction& tf, const ClassifyContext* context) const;

    /// Adds a format, or replaces the one of the same name and kind. Thread-safe, as the kind
    /// registry is.
    static void add(TfFileFormat format);
    /// Formats of `kind` go with it (TransferFunction::unregisterKind calls this).
    static void removeKind(const QString& kind);
    /// The formats claiming `path`, the first to ask first: longest suffix, then priority.
    static std::vector<TfFileFormat> forPath(const QString& path);
    /// The formats of this name, the highest priority first.
    static std::vector<TfFileFormat> byName(const QString& name);
    /// Every format, in registration order.
    static std::vector<TfFileFormat> all();
};

}  // namespace tfd
