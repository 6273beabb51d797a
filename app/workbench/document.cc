#include "app/workbench/document.h"

#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>
#include <chrono>

#include "core/io/model_file.h"
#include "core/io/model_file_geometry.h"

namespace flexdyn::workbench {
namespace {

CompileResult CompileSpec(const ModelSpec& spec, int generation) {
  const auto start = std::chrono::steady_clock::now();
  CompileResult result;
  result.generation = generation;
  if (spec.bodies.empty()) {
    result.diagnostics.Error(SourceLoc{spec.source_file}, "bodies",
                             "a model needs at least one body",
                             "add a body (double-click in the topology graph)");
  } else {
    try {
      result.model = Compile(spec, CompileOptions{}, &result.diagnostics);
    } catch (const std::exception& e) {  // a worker's boundary (STYLE.md "Errors")
      result.diagnostics.Error(SourceLoc{spec.source_file}, "", e.what());
    }
    if (result.diagnostics.has_errors()) result.model.reset();
  }
  result.elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

Document::Document(QObject* parent) : QObject(parent) {
  connect(&undo_stack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit dirtyChanged(!clean); });
  connect(&watcher_, &QFutureWatcher<CompileResult>::finished, this, &Document::onCompileFinished);
  resetToNew();
}

Document::~Document() { watcher_.waitForFinished(); }

QString Document::displayName() const {
  if (path_.isEmpty()) return QString::fromStdString(spec_.name.empty() ? "untitled" : spec_.name);
  return QFileInfo(path_).fileName();
}

void Document::resetToNew() {
  undo_stack_.clear();
  load_diagnostics_ = Diagnostics{};
  spec_ = ModelSpec{};
  spec_.name = "untitled";
  path_.clear();
  emit pathChanged(path_);
  scheduleCompile();
  emit replaced();
  emit specChanged();
}

bool Document::load(const QString& path, Diagnostics* diagnostics) {
  if (!QFileInfo(path).isFile()) {
    diagnostics->Error(SourceLoc{path.toStdString()}, "", "no such file");
    return false;
  }
  spec_ = io::ReadModelFile(path.toStdString(), diagnostics);
  load_diagnostics_ = *diagnostics;
  undo_stack_.clear();
  path_ = path;
  emit pathChanged(path_);
  scheduleCompile();
  emit replaced();
  emit specChanged();
  return true;
}

bool Document::saveAs(const QString& path, QString* error) {
  std::string message;
  if (!io::WriteModelFile(spec_, path.toStdString(), &message)) {
    if (error) *error = QString::fromStdString(message);
    return false;
  }
  // Relative mesh paths now count from the new file (WriteModelFile wrote them so).
  for (BodySpec& body : spec_.bodies)
    for (GeometrySpec& shape : body.geometry)
      if (!shape.mesh_file.empty())
        shape.mesh_file = io::RebaseRelativePath(shape.mesh_file, spec_.source_file, path.toStdString());
  spec_.source_file = path.toStdString();
  path_ = path;
  undo_stack_.setClean();
  emit pathChanged(path_);
  return true;
}

bool Document::loadRecovered(const QString& recovery_path, const QString& original_path,
                             Diagnostics* diagnostics) {
  if (!load(recovery_path, diagnostics)) return false;
  path_ = original_path;
  if (!original_path.isEmpty()) spec_.source_file = original_path.toStdString();
  undo_stack_.resetClean();  // the recovered state is not on disk: dirty
  emit pathChanged(path_);
  return true;
}

void Document::replaceSpec(const ModelSpec& spec) {
  spec_ = spec;
  scheduleCompile();  // first, so that isCompiling() is true for the views
  emit specChanged();
}

void Document::applyField(const io::FieldDescriptor& field, int index, const io::FieldValue& value) {
  field.set(&spec_, index, value);
  scheduleCompile();
  emit specChanged();
}

void Document::setNodePosition(const std::string& node, const Eigen::Vector2d& xy) {
  spec_.layout.node_positions[node] = xy;
  emit layoutChanged();
}

void Document::scheduleCompile() {
  ++generation_;
  if (compile_running_) return;  // onCompileFinished starts the newest one
  compile_running_ = true;
  const ModelSpec snapshot = spec_;
  const int generation = generation_;
  watcher_.setFuture(QtConcurrent::run([snapshot, generation] { return CompileSpec(snapshot, generation); }));
}

void Document::onCompileFinished() {
  compile_running_ = false;
  CompileResult result = watcher_.result();
  if (result.generation != generation_) {  // stale: the spec changed meanwhile
    --generation_;
    scheduleCompile();
    return;
  }
  model_ = result.model;
  diagnostics_ = Diagnostics{};
  if (undo_stack_.index() == 0) diagnostics_.Append(load_diagnostics_);
  diagnostics_.Append(result.diagnostics);
  if (diagnostics_.has_errors()) model_.reset();
  compiled_generation_ = result.generation;
  emit compiled();
}

}  // namespace flexdyn::workbench
