#pragma once
// Another tool's file for the example's kind, registered with the host (tfd::TfFileFormat): a
// bands table as CSV, ".bands.csv", one band a line ("centre,width,#rrggbb,opacity") after a
// "# range MIN MAX" line. File > Import / Export Transfer Function and `tfdesigner-cli tf convert`
// pick it by the name's ending; it goes when the plugin is unloaded, with its kind.
#include <tfd/TfFileFormat.h>

namespace example {

tfd::TfFileFormat bandsCsvFormat();

}  // namespace example
