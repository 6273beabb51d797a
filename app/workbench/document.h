#pragma once
// Document: one open model. Owns the ModelSpec, its file path, the dirty state (the undo stack's
// clean index) and the QUndoStack. Editors never change the spec directly: they push the
// commands of spec_commands.h, which call replaceSpec()/applyField() here. After every change
// the spec is recompiled on a worker thread (newest request wins, stale results are dropped) and
// compiled() publishes the Model (nullptr on errors) and the diagnostics.
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <memory>

#include "core/io/spec_fields.h"
#include "core/model/diagnostics.h"
#include "core/model/model.h"
#include "core/model/model_spec.h"

namespace flexdyn::workbench {

/// What the compile worker returns.
struct CompileResult {
  int generation = 0;
  std::shared_ptr<const Model> model;  ///< nullptr when the spec has errors
  Diagnostics diagnostics;
  double elapsed_ms = 0.0;
};

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  /// An empty model (no bodies) named "untitled".
  void resetToNew();
  /// Reads a model file; on errors the spec holds what could be read and *diagnostics says why.
  /// Returns false only if the file could not be read at all (then nothing changes).
  bool load(const QString& path, Diagnostics* diagnostics);
  /// Loads an autosaved recovery file as the unsaved state of `original_path` (may be empty).
  bool loadRecovered(const QString& recovery_path, const QString& original_path,
                     Diagnostics* diagnostics);
  /// Writes the spec atomically (io::WriteModelFile) and marks the document clean.
  bool saveAs(const QString& path, QString* error);

  const ModelSpec& spec() const { return spec_; }
  QString path() const { return path_; }
  QString displayName() const;
  bool isDirty() const { return !undo_stack_.isClean(); }
  QUndoStack* undoStack() { return &undo_stack_; }

  /// The last compile result (model and diagnostics of the newest finished compile).
  std::shared_ptr<const Model> model() const { return model_; }
  const Diagnostics& diagnostics() const { return diagnostics_; }
  bool hasErrors() const { return diagnostics_.has_errors(); }
  /// True while a compile of the current spec is pending or running.
  bool isCompiling() const { return compiled_generation_ != generation_; }

  // Called by undo commands only (spec_commands.cc).
  void replaceSpec(const ModelSpec& spec);
  void applyField(const io::FieldDescriptor& field, int index, const io::FieldValue& value);
  /// Layout only (the engine ignores it): no recompile, layoutChanged() instead of specChanged().
  void setNodePosition(const std::string& node, const Eigen::Vector2d& xy);

 signals:
  /// The spec changed (any edit, undo, redo, load).
  void specChanged();
  /// A different model replaced the document's (load, new): selections are void.
  void replaced();
  void layoutChanged();
  void pathChanged(const QString& path);
  void dirtyChanged(bool dirty);
  void compiled();

 private:
  void scheduleCompile();
  void onCompileFinished();

  ModelSpec spec_;
  QString path_;
  QUndoStack undo_stack_;
  std::shared_ptr<const Model> model_;
  Diagnostics diagnostics_;
  Diagnostics load_diagnostics_;  // the reader's, shown until the first edit after load()
  int generation_ = 0;           // of the current spec
  int compiled_generation_ = 0;  // of model_/diagnostics_
  bool compile_running_ = false;
  QFutureWatcher<CompileResult> watcher_;
};

}  // namespace flexdyn::workbench
