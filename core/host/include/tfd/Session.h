#pragma once
#include "tfd/tfhost_export.h"
// The session file: a versioned JSON document holding the volume's source, the active TF, the
// history tree with its snapshots, the view state and the states plugins choose to save.
// Format (version 1):
//   { "format": "tfdesigner-session", "version": 1, "volume": { "source": "...",
//     "dimensions": [x, y, z], "type": "int16", "checksum": "sha1:..." }, "transferFunction": {...}, "view": {...},
//     "history": {...}, "derived": { "<key>": {...} }, "plugins": { "<plugin id>": {...} } }
// "derived" holds the document's persistent derived fields (costly to recompute: map
// coordinates). TFs and plugin states that no loaded plugin reads are kept as they are and
// written back unchanged.
// Writes go through QSaveFile: an interrupted save leaves the previous file intact.

#include "tfd/Document.h"

#include <QCoreApplication>
#include <QJsonObject>

#include <optional>

namespace tfd {

struct TFHOST_EXPORT Session {
    Q_DECLARE_TR_FUNCTIONS(tfd::Session)

public:
    static constexpr int kFormatVersion = 1;
    static inline const char* kFormatName = "tfdesigner-session";

    struct Contents {
        QString volumeSource;
        QString volumeChecksum;                        // empty in files that have none
        std::optional<std::array<int, 6>> volumeCrop;  // the source's voxels the session's volume is (Crop to box)
        std::unique_ptr<TransferFunction> tf;
        ViewState view;
        QJsonObject history;
        QJsonObject derived;
        QJsonObject plugins;
        QJsonObject render;  // the 3D view's rendering settings (back-end, projection, shading, lights); empty in older files
        QStringList notes;   // what could not be shown (a TF kind whose plugin is not loaded)
    };

    static QJsonObject toJson(const Document& document, const QJsonObject& pluginStates = {}, const QJsonObject& render = {});
    // Before the checksum is compared: a session of a cropped volume crops the freshly opened
    // source the same way. False with *error when the open volume is cropped otherwise.
    static bool cropAsSaved(const Contents& contents, Document& document, QString* error);
    // The TF, view, history and derived data into a document whose volume is already open;
    // `notes` receives what is kept but cannot be shown.
    static bool save(const Document& document, const QString& path, QString* error, const QJsonObject& pluginStates = {},
                     const QJsonObject& render = {});
    // Parses and checks everything before anything is applied; nullopt with *error naming the file
    // and the problem (not a session, newer version, broken TF or history).
    static std::optional<Contents> load(const QString& path, QString* error);
    static std::optional<Contents> fromJson(const QJsonObject& json, QString* error);
    // Where autosave writes this process's recovery file, and the recovery files that crashed
    // processes left behind (their process is gone).
    static QString recoveryPath();
    static QStringList orphanedRecoveryFiles();

    static bool apply(Contents contents, Document& document, QString* error, QStringList* notes = nullptr);
};

}  // namespace tfd
