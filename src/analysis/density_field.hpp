// The density field the analysis reads: the recorded series of observe/.
#pragma once

#include "observe/density_series.hpp"

namespace granpipe::analysis {

using DensityField = granpipe::DensitySeries;

}  // namespace granpipe::analysis
