#pragma once
// The frequency-response table `flexdyn-cli freqresp` writes: CSV with the header
// w_rad_s,re,im,mag_dB,phase_deg and one row per frequency, 17 significant digits.
// The plots export their data in it; flexdyn-plot reads it back.

#include <QString>

#include "core/linear/frequency_response.h"

namespace flexdyn::widgets {

/// Header line of the table (without the newline).
inline constexpr const char* kFreqCsvHeader = "w_rad_s,re,im,mag_dB,phase_deg";

/// Writes `response` to `path`. Returns false and sets *error (if non-null) when the file cannot
/// be written or the response's vectors differ in length.
bool WriteFreqResponseCsv(const linear::FrequencyResponse& response, const QString& path,
                          QString* error);

/// Reads a table written by WriteFreqResponseCsv or `flexdyn-cli freqresp` into *response
/// (input/output names left empty). Returns false and sets *error ("file:line: ...") on a
/// missing file, a wrong header or a malformed row.
bool ReadFreqResponseCsv(const QString& path, linear::FrequencyResponse* response, QString* error);

}  // namespace flexdyn::widgets
