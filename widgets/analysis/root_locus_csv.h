#pragma once
// The root locus as CSV, in the format of `flexdyn-cli rlocus`: header "k,branch,re,im", one row
// per (gain sample, branch), branches 1-based, numbers with 17 significant digits.

#include <QString>
#include <string>

#include "core/linear/root_locus.h"

namespace flexdyn::widgets {

std::string FormatRootLocusCsv(const linear::RootLocus& locus);

/// Writes FormatRootLocusCsv to `path`; false and *error (if non-null) when it cannot.
bool WriteRootLocusCsv(const linear::RootLocus& locus, const QString& path, QString* error);

}  // namespace flexdyn::widgets
