#pragma once
// The flexdyn-cli command lines that reproduce what the workbench does with a document (File >
// Command lines): validate, simulate with the model's settings, plot, eigenvalues.
#include <QString>

#include "core/model/model_spec.h"

namespace flexdyn::workbench {

/// One command per line, shell-quoted, for the model saved at `model_path`.
QString CliCommandLines(const ModelSpec& spec, const QString& model_path);

}  // namespace flexdyn::workbench
