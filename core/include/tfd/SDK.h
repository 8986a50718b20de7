#pragma once
// Everything a TF Designer plugin needs, in one include.
#include "tfd/Commands.h"
#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"
#include "tfd/HistoryTree.h"
#include "tfd/JobRunner.h"
#include "tfd/PluginInterface.h"
#include "tfd/Session.h"
#include "tfd/VolumeIO.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/Version.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"
