#pragma once
#include "tfd/tfhost_export.h"
// TF files, any format: which format a file is, reading and writing it, and what a format cannot
// hold. Dispatch only: each format is a TfFileFormat (TfFileFormat.h) in one registry, the host's
// in core/host/src/formats/ (native .json, ParaView .pv.json, Slicer .vp and .vp.json, ImageVis3D
// .1dt, Voreen .tfi, Inviwo .itf) and a plugin's with its kind. Here, once for all of them: the
// file is opened and refused above kMaxFileBytes, the message names the file, and a write goes
// through QSaveFile, so a failed one leaves the old file as it was.
//
// Choosing a format: by name when one is given (`tf convert --format`), else by the file's suffix,
// longest first. Among formats claiming the same file, the first by priority that holds the TF
// writes it (a plugin's Slicer format takes its 2D TF; the host's takes a 1D one), and the first
// that reads reads it.

#include "tfd/TfFileFormat.h"

#include <QCoreApplication>
#include <QStringList>

#include <optional>

namespace tfd {

class TFHOST_EXPORT TfFormats {
    Q_DECLARE_TR_FUNCTIONS(tfd::TfFormats)

public:
    static constexpr qint64 kMaxFileBytes = 64 * 1024 * 1024;  // no TF file of any tool comes near

    // Adds the host's formats (native JSON, ParaView, 3D Slicer, ImageVis3D, Voreen, Inviwo) to the
    // SDK's TfFileFormat registry, once; every function here does it first. The hosts call it at
    // start, so a plugin that reads TF files through TfFileFormat finds them.
    static void registerBuiltIns();

    // The format that reads `path` (with `tf`: the one that writes it); nullopt when none claims it.
    static std::optional<TfFileFormat> formatForPath(const QString& path, const TransferFunction* tf = nullptr,
                                                     const ClassifyContext* context = nullptr);
    // By name ("native", "paraview", "slicer-vp", ..., a plugin's "paraview-2d"), likewise.
    static std::optional<TfFileFormat> formatByName(const QString& name, const TransferFunction* tf = nullptr,
                                                    const ClassifyContext* context = nullptr);
    static QStringList formatNames();
    // For file dialogs: all TFs first, then one filter per format.
    static QStringList nameFilters();

    // `formatName` empty: by the file's suffix. Null or false with `error` naming the file.
    static std::unique_ptr<TransferFunction> read(const QString& path, const TfReadOptions& options, QString* error, const QString& formatName = {});
    static bool write(const TransferFunction& tf, const QString& path, const TfWriteOptions& options, QString* error, const QString& formatName = {});
    // In-memory forms, for tests and tools.
    static std::unique_ptr<TransferFunction> parse(const QByteArray& bytes, const QString& formatName, const TfReadOptions& options, QString* error);
    static std::optional<QByteArray> serialise(const TransferFunction& tf, const QString& formatName, const TfWriteOptions& options, QString* error);

    // What writing `tf` in `format` cannot keep, one phrase each (empty: nothing). The shell and
    // the CLI say it whenever they export.
    static QStringList lostIn(const TransferFunction& tf, const TfFileFormat& format, const ClassifyContext* context = nullptr);
    // What a TF holds, in a few words ("12 points over [-1000, 3000]", "kind som-map").
    static QString describe(const TransferFunction& tf);

    // A TF file's bytes; nullopt, with the message, when it cannot be read or is over kMaxFileBytes.
    static std::optional<QByteArray> readTfFile(const QString& path, QString* error);
    // Writes atomically (QSaveFile); false with the message naming the file.
    static bool writeTfFile(const QString& path, const QByteArray& bytes, QString* error);
};

}  // namespace tfd
