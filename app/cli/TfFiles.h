#pragma once
// Reading and writing TF files for the CLI's commands, with the notes a user needs on stderr:
// which map of a ParaView preset file was taken, and what an export's format could not hold.

#include "tfd/TfFormats.h"

#include <functional>

namespace cli {

// Any kind and format TfFormats reads; `map` picks a map of a ParaView preset file by name.
// Without one, a file of several maps gives its first, with a note naming the others. A TF of a
// kind no loaded plugin registers is refused with what `explainMissingKind` says of it (which
// plugin declares it, and why that one is not loaded).
std::unique_ptr<tfd::TransferFunction> readTransferFunction(const QString& path, const QString& map, std::optional<tfd::ValueRange> range,
                                                            QString* error, const std::function<QString(const QString&)>& explainMissingKind = {});
// After a write: "note: FORMAT cannot hold ..." for what the format dropped, if anything.
// `formatName` empty: the format the file's name picks.
void noteWhatIsLost(const tfd::TransferFunction& tf, const QString& path, const QString& formatName);

}  // namespace cli
