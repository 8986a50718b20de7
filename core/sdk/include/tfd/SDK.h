#pragma once
/// @file
/// Everything a TF Designer plugin needs, in one include: the model (volume, TFs and the render
/// contract, document, commands, history, derived data), the plugin contract with its services
/// and CLI commands, the interaction state, the job runner and the 1D presets. Nothing of the
/// application's import, renderers or other designers.
#include "tfd/Classification.h"
#include "tfd/ColourMaps.h"
#include "tfd/Commands.h"
#include "tfd/Derivatives.h"
#include "tfd/DerivedData.h"
#include "tfd/Document.h"
#include "tfd/HistoryTree.h"
#include "tfd/InteractionState.h"
#include "tfd/JobRunner.h"
#include "tfd/Occlusion.h"
#include "tfd/PluginInterface.h"
#include "tfd/Presets.h"
#include "tfd/SlicerVolumeProperty.h"
#include "tfd/TfFileFormat.h"
#include "tfd/TransferFunction.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/Version.h"
#include "tfd/ViewState.h"
#include "tfd/Visibility.h"
#include "tfd/Volume.h"
#include "tfd/VoxelFeatures.h"
