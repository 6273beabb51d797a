#pragma once
// File actions of a window's document: new, open, save, save as, revert, recent files, the
// dirty-state prompt. Saving goes through io::WriteModelFile (atomic: temporary file, fsync,
// rename). A model with errors can be saved (with a warning in the status bar).
#include <QObject>
#include <QStringList>

#include "app/workbench/document.h"

class QWidget;

namespace flexdyn::workbench {

class FileController : public QObject {
  Q_OBJECT
 public:
  FileController(Document* document, QWidget* window);

  void newDocument();
  /// Opens a model file (after the dirty prompt). Returns false if it could not be read.
  bool open(const QString& path);
  void openDialog();
  bool save();
  bool saveAs();
  /// Saves to `path` without a dialog.
  bool saveTo(const QString& path);
  void revert();
  /// Exports the model as YAML text to `path` (everything inline, no side files).
  bool exportYaml(const QString& path);
  /// The dirty prompt: true if the caller may discard the document. `interactive` false
  /// answers "discard" (headless runs).
  bool maybeDiscard();
  QStringList recentFiles() const;
  /// Diagnostics of the last open() (reader problems: shown until the next compile).
  const Diagnostics& openDiagnostics() const { return open_diagnostics_; }

 signals:
  void recentFilesChanged();
  void message(const QString& text);

 private:
  void addRecent(const QString& path);
  Document* document_;
  QWidget* window_;
  Diagnostics open_diagnostics_;
};

}  // namespace flexdyn::workbench
