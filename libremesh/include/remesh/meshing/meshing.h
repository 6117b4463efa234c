// The post-processing of Section 7 and beyond, one header per algorithm: relaxation (relax.h), bridged and pinched faces (bridges.h), pairing of odd faces (pairing.h), defect reduction (defects.h), lifting to 3D (lifter.h), the split into quads of the all-quad output (quads.h).
#pragma once

#include "remesh/meshing/bridges.h"
#include "remesh/meshing/defects.h"
#include "remesh/meshing/lifter.h"
#include "remesh/meshing/pairing.h"
#include "remesh/meshing/quads.h"
#include "remesh/meshing/relax.h"
