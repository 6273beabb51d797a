#pragma once
// The diagnostics list: every error, warning and note of the last compile with a severity
// icon; activating one reports its field path ("bodies[hub].inertia").
#include <QTreeWidget>

#include "core/model/diagnostics.h"

namespace flexdyn::widgets {

class DiagnosticsView : public QTreeWidget {
  Q_OBJECT
 public:
  explicit DiagnosticsView(QWidget* parent = nullptr);
  void setDiagnostics(const Diagnostics& diagnostics);

 signals:
  void diagnosticActivated(const QString& field_path);
};

}  // namespace flexdyn::widgets
