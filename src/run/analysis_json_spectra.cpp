#include "run/analysis_json_spectra.hpp"

#include "analysis/json_record.hpp"

namespace granpipe {

GRANPIPE_JSON_FIELDS_EXTENDING(SpatialSection, analysis::SpatialSpectrum, effective_samples, test)
GRANPIPE_JSON_FIELDS_EXTENDING(SlopeFit, analysis::SpectralSlope, criterion)
GRANPIPE_JSON_FIELDS(TimeSpectrumSection, window_length_m, windows, samples, dt_s, first_step, psd,
                     local_slope, com_velocity_m_s, grain_passage_hz, f_top_hz, slope,
                     vs_four_thirds)

}  // namespace granpipe
