#pragma once
// Another tool's file for the example's kind, registered with the host (tfd::KindFileFormat): a
// bands table as CSV, ".bands.csv", one band a line ("centre,width,#rrggbb,opacity") after a
// "# range MIN MAX" line. File > Import / Export Transfer Function and `tfdesigner-cli tf convert`
// pick it by the name's ending; it goes when the plugin is unloaded, with its kind.
#include <tfd/KindFileFormats.h>

namespace example {

tfd::KindFileFormat bandsCsvFormat();

}  // namespace example
